#!/usr/bin/env bash
# Installs everything the study needs, idempotently (a second run does nothing):
#   Debian packages  yade (2023.02a), liggghts (3.8.0), python3-venv where missing
#   .venv/           the harness' Python environment with the pinned PyPI packages of
#                    pyproject.toml, including lammps[mpi] (LAMMPS 22 Jul 2025 with BPM)
#   .venv/lammps_plugin/beam_plastic.so   the beam/plastic bond style (lammps_plugin/), built
#                    against the wheel's headers, again only when its sources change
#   .venv/liggghts_ff/lmp_auto   LIGGGHTS_Flexible_Fibers (bond_style gran) at its pinned commit,
#                    from ../shared/vendor or GitHub, again only when the pin changes
set -euo pipefail
cd "$(dirname "$0")"

apt_pkgs=()
command -v yade >/dev/null 2>&1 || apt_pkgs+=(yade)
command -v liggghts >/dev/null 2>&1 || apt_pkgs+=(liggghts)
# LIGGGHTS under MPI (NP=N): Debian's Open MPI launcher (liggghts pulls it in via mpi-default-bin)
[ -x /usr/bin/mpirun ] || apt_pkgs+=(openmpi-bin)
python3 -c "import venv, ensurepip" >/dev/null 2>&1 || apt_pkgs+=(python3-venv)
# the LAMMPS plugin (lammps_plugin/build.sh) is compiled here
command -v g++ >/dev/null 2>&1 || apt_pkgs+=(g++)
command -v make >/dev/null 2>&1 || apt_pkgs+=(make)
# LIGGGHTS with the bond package (liggghts_fork/build.sh) is compiled with Open MPI
dpkg -s libopenmpi-dev >/dev/null 2>&1 || apt_pkgs+=(libopenmpi-dev)
if [ ${#apt_pkgs[@]} -gt 0 ]; then
    echo "install: apt-get install ${apt_pkgs[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${apt_pkgs[@]}" >/dev/null
fi

[ -x .venv/bin/python ] || python3 -m venv .venv
stamp=".venv/.installed-$(sha1sum pyproject.toml | cut -c1-12)"
if [ ! -f "$stamp" ]; then
    echo "install: pip install the pinned packages of pyproject.toml into .venv"
    .venv/bin/python -m pip install -q --upgrade pip
    .venv/bin/python -c 'import tomllib; print("\n".join(tomllib.load(open("pyproject.toml", "rb"))["project"]["dependencies"]))' > .venv/requirements.txt
    .venv/bin/python -m pip install -q -r .venv/requirements.txt
    rm -f .venv/.installed-*
    touch "$stamp"
fi

# the beam/plastic LAMMPS plugin: stamp = hash of its sources (harness/run/plugin.source_hash)
plugin_src=$(LC_ALL=C ls lammps_plugin/*.h lammps_plugin/*.cpp lammps_plugin/*.sh | LC_ALL=C sort)
plugin_stamp=".venv/lammps_plugin/.built-$(cat $plugin_src | sha1sum | cut -c1-12)"
if [ ! -f "$plugin_stamp" ] || [ ! -f .venv/lammps_plugin/beam_plastic.so ]; then
    echo "install: build the beam/plastic LAMMPS plugin into .venv/lammps_plugin"
    lammps_plugin/build.sh .venv/lammps_plugin >/dev/null
    rm -f .venv/lammps_plugin/.built-*
    touch "$plugin_stamp"
fi

# LIGGGHTS with the bond package (the bonded LIGGGHTS decks); Debian's liggghts stays the
# rigid-grain code
liggghts_fork/build.sh .venv/liggghts_ff
