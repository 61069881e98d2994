#!/bin/sh
# Installs exactly the Debian 12 packages grainpulse needs to build and test.
# Non-interactive and idempotent: packages already present are left alone.
# lammps (its `lmp`) with python3-h5py/numpy: the independent engine of tests/lammps/ and
# bench/compare-lammps.sh (the tests skip, visibly, where they are absent).
# python3-ase, python3-vtk9, python3-mdanalysis: the readers tests/export/readers.py opens
# `grainpulse export`'s files and run.h5 with (the tests skip, visibly, where they are absent).
# libopenmpi-dev/openmpi-bin: `grainpulse sweep` across MPI ranks (the build turns GRAINPULSE_MPI on
# when it finds them) and its mpirun tests.
set -eu
PACKAGES="
  cmake g++ make pkg-config ccache
  libhdf5-dev libeigen3-dev libfmt-dev nlohmann-json3-dev libtoml11-dev libcli11-dev
  libosmesa6-dev libimgui-dev libstb-dev libglfw3-dev libpng-dev libdeflate-dev
  libavcodec-dev libavformat-dev libavutil-dev
  libfftw3-dev libplplot-dev plplot-driver-cairo libboost-dev
  catch2 libbenchmark-dev
  clang libclang-rt-14-dev
  xvfb xauth
  lammps python3-h5py python3-numpy python3-matplotlib
  python3-ase python3-vtk9 python3-mdanalysis
  libopenmpi-dev openmpi-bin
"
missing=""
for p in $PACKAGES; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  # shellcheck disable=SC2086
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi
