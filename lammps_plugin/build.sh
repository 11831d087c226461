#!/usr/bin/env bash
# Builds the beam/plastic LAMMPS plugin against the headers of the pinned PyPI wheel:
#   lammps_plugin/build.sh [OUT_DIR]     (default .venv/lammps_plugin; run from anywhere)
# -> OUT_DIR/beam_plastic.so, loaded with `plugin load OUT_DIR/beam_plastic.so`.
# The wheel's CMake package is broken (its targets point at a missing lmp), so plain g++:
# the wheel's LAMMPS headers and the MPICH wheel's mpi.h (the MPI its liblammps links).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(dirname "$here")"
out="${1:-$repo/.venv/lammps_plugin}"
py="$repo/.venv/bin/python"
inc="$("$py" -c 'import lammps, os; print(os.path.join(os.path.dirname(lammps.__file__), "include", "lammps"))')"
mkdir -p "$out"
${CXX:-g++} -std=c++17 -O2 -fPIC -shared -Wall -Wno-unused-result \
    -I"$inc" -I"$repo/.venv/include" -I"$here" \
    "$here"/beam_plastic_plugin.cpp "$here"/bond_beam_plastic.cpp "$here"/fix_beam_plastic_state.cpp "$here"/fix_contact_energy.cpp \
    -o "$out/beam_plastic.so.tmp"
mv "$out/beam_plastic.so.tmp" "$out/beam_plastic.so"
echo "built $out/beam_plastic.so"
