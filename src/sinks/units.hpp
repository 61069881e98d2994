// The units of everything grainpulse stores, as H5MD `unit` strings (H5MD 1.1 units module: unit
// symbols separated by spaces, each with an optional signed power). Declared once: run.h5's `unit`
// attributes and the exported files' headers are written from these.
//
// grainpulse computes in reduced units (scene.hpp): lengths in r_c (the grain diameter), masses in
// m_0 (the pristine grain's mass, physics.mass), times in tau (the unit in which gravity is
// physics.g r_c tau-2). No SI symbol fits, so these are named for what they are. Depths count grains
// (1D) or rows/layers below the surface: "row".
#pragma once

namespace gp::units {

inline constexpr const char* kLength = "r_c";
inline constexpr const char* kMass = "m_0";
inline constexpr const char* kTime = "tau";
inline constexpr const char* kVelocity = "r_c tau-1";
inline constexpr const char* kEnergy = "m_0 r_c+2 tau-2";
inline constexpr const char* kForce = "m_0 r_c tau-2";
inline constexpr const char* kDepth = "row";
inline constexpr const char* kSpeed = "row tau-1";  // c(z): rows per unit time

// What the symbols mean, stored beside them (/h5md/modules/units@system).
inline constexpr const char* kSystem =
    "grainpulse reduced units: r_c = grain diameter, m_0 = pristine grain mass (physics.mass), tau = time unit in "
    "which gravity is physics.g r_c tau-2; row = one grain (1D) or row/layer (2D/3D) of depth";

}  // namespace gp::units
