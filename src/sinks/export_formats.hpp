// Snapshots in the formats the field's tools open, one ExportFrame (sinks/export_frame.hpp) at a time.
// Each returns the frame's text; frames appended one after another make the multi-frame extxyz and
// LAMMPS dump files (VTK has one file per frame). Numbers are written to 17 digits: what a reader
// gets back is what run.h5 holds. Units: sinks/units.hpp, named in each frame's header.
//
//   extxyz       ASE's extended XYZ: Lattice (x, y, z sides), pbc, Properties species:pos:velocities:
//                mass:kinetic_energy:contact_force:id:fixed; species X (grains are no element)
//   lammps-dump  LAMMPS's text dump (ITEM: TIMESTEP / NUMBER OF ATOMS / BOX BOUNDS / ATOMS id type
//                x y z vx vy vz ke fx fy fz mass), type 1 free grain, 2 fixed bottom row
//   vtk          legacy VTK POLYDATA: grains as points (one vertex cell each) with point data
//                velocity, kinetic_energy, contact_force, mass, id; and the force chains, a second
//                file of one line per contact with cell data force, force_dynamic
#pragma once

#include <string>

#include "sinks/export_frame.hpp"

namespace gp {

std::string extxyz_frame(const ExportFrame& f);
std::string lammps_dump_frame(const ExportFrame& f);
std::string vtk_grains(const ExportFrame& f);
std::string vtk_force_chains(const ExportFrame& f);

}  // namespace gp
