#!/usr/bin/env bash
# Builds LIGGGHTS_Flexible_Fibers (LIGGGHTS with the bond package: bond_style gran) at its pinned
# commit, with this folder's patches, into DEST (default .venv/liggghts_ff): DEST/lmp_auto and
# DEST/.built-<commit>-<hash of the patches>, rebuilt when either changes.
# Source: ../shared/vendor/<tarball> when present (sha256 checked), else the commit from GitHub.
# Patches (docs/bond-mapping.md section 5): bond_history_zero.patch -- bonds read by read_data
# start with a history of uninitialised memory, from which bond_gran takes its length
# (measured: 2.7e180 m), so the history of every bond read is zeroed; broken_bond_contact.patch
# -- a bond broken by a stress style kept its pair's contact switched off
# (disableNormalContact) until the next re-neighbouring, while the pair interpenetrated (3% of
# d_p measured) and then sprang apart with energy it never had (a single rod at 5 m/s: kinetic
# energy x300), so the break clears the atoms' bond type at once, as the soft styles do;
# energy_budget.patch -- fix energy/budget, the bonded runs' energy budget measured where the
# contact models and bond_gran compute their forces (reads only: the same runs bit for bit);
# setup_bond_history.patch -- a run's setup re-advanced bond_gran's incremental shear, twist and
# bending springs (one more step's increment with the full-step velocities at every `run`, and
# the decks run in chunks): measured by the budget as energy created, 1.6% of the kinetic energy
# of the smoke rods at vbar0 = 0.113 and x62 with elastic connectors; the setup now applies the
# stored history as the contact models do (shearupdate off at setup); slip_midpoint.patch --
# the incremental shear, twist and bending springs took the step's motion about the chord at the
# step's end, a false slip for a pair spinning with components along and across its bond:
# measured as energy created by a free spinning cube (1.9e-2 of its kinetic energy in 500k steps
# at 3e4 rad/s, runaway at 7.8e4), now taken about the step's midpoint chord (1e-8 to 1e-6).
# Measured: Debian gcc 12 + libopenmpi-dev, VTK and superquadrics off, 4-9 min at -j2.
set -euo pipefail
COMMIT=0fc7c5b048a15d8f20bfd7249bc73c7c5aa3215c
REPO_URL=https://github.com/schrummy14/LIGGGHTS_Flexible_Fibers
TARBALL=LIGGGHTS_Flexible_Fibers-${COMMIT:0:7}.tar.gz
SHA256=ac728e763d1c443ff93e51ddf287022cc34e769cb3f4b8b77272697e1a57d4d7

here="$(cd "$(dirname "$0")/.." && pwd)"
dest="${1:-$here/.venv/liggghts_ff}"
patches=$(LC_ALL=C ls "$here"/liggghts_fork/*.patch | LC_ALL=C sort)
stamp="$dest/.built-$COMMIT-$(cat $patches | sha1sum | cut -c1-12)"
if [ -x "$dest/lmp_auto" ] && [ -f "$stamp" ]; then
    exit 0
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
vendor="$here/../shared/vendor/$TARBALL"
if [ -f "$vendor" ]; then
    echo "$SHA256  $vendor" | sha256sum -c --quiet - \
        || { echo "liggghts_fork: $vendor does not have the pinned sha256 $SHA256" >&2; exit 3; }
    tar -xzf "$vendor" -C "$work"
    src="$(echo "$work"/*/src)"
else
    git clone -q "$REPO_URL" "$work/ff"
    git -C "$work/ff" checkout -q "$COMMIT"
    src="$work/ff/src"
fi
for p in $patches; do
    (cd "$src/.." && patch -s -p1 < "$p") || { echo "liggghts_fork: $p does not apply" >&2; exit 5; }
done
sed -e 's/^USE_VTK = .*/USE_VTK = "OFF"/' -e 's/^USE_SUPERQUADRICS = .*/USE_SUPERQUADRICS = "OFF"/' \
    "$src/MAKE/Makefile.user_default" > "$src/MAKE/Makefile.user"
echo "liggghts_fork: make auto in $src (several minutes)" >&2
(cd "$src" && make -j"${JOBS:-2}" auto > "$work/build.log" 2>&1) \
    || { tail -30 "$work/build.log" >&2; echo "liggghts_fork: the build failed" >&2; exit 4; }
mkdir -p "$dest"
rm -f "$dest"/.built-*
install -m 755 "$src/lmp_auto" "$dest/lmp_auto"
touch "$stamp"
