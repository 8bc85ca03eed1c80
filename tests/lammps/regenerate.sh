#!/usr/bin/env bash
# Regenerate every LAMMPS reference fixture under tests/lammps/fixtures/ from scratch.
#
#   tests/lammps/regenerate.sh [CASE ...]      (default: all cases in tests/lammps/cases/)
#
# Needs Debian's LAMMPS (`apt-get install -y lammps`: /usr/bin/lmp, 29 Sep 2021) and python3
# (standard library only). Each case runs twice on one core: the reference run and a twin whose
# initial x are perturbed by 1e-15 relative, so the fixture records how fast round-off grows.
# Raw dumps go to build/lammps/ (ignored by git); only the compact fixtures are committed.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
lmp="${LMP:-lmp}"
scratch="${LAMMPS_SCRATCH:-$root/build/lammps}"
fixtures="$here/fixtures"

command -v "$lmp" >/dev/null || { echo "regenerate.sh: '$lmp' not found (apt-get install -y lammps)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "regenerate.sh: python3 not found" >&2; exit 2; }

version="$("$lmp" -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - //p' | head -n1)"
pkg="$(dpkg-query -W -f='${Version}' lammps 2>/dev/null || echo unknown)"
version="$version (Debian package lammps $pkg)"

if [ $# -gt 0 ]; then cases=("$@"); else
  cases=(); for f in "$here"/cases/*.lmp; do cases+=("$(basename "$f" .lmp)"); done
fi

mkdir -p "$scratch" "$fixtures/data"
cd "$here"   # in.granular.lmp includes cases/<case>.lmp relative to here
for c in "${cases[@]}"; do
  [ -f "cases/$c.lmp" ] || { echo "regenerate.sh: no case $c" >&2; exit 1; }
  echo "== $c" >&2
  for variant in ref twin; do
    data="$scratch/$c.$variant.data"
    dump="$scratch/$c.$variant.dump"
    if [ "$variant" = twin ]; then perturb=--perturb; else perturb=; fi
    python3 fixture_tools.py data "$c" "$data" $perturb
    rm -f "$dump"
    "$lmp" -nocite -screen none -log "$scratch/$c.$variant.log" \
      -var case_file "cases/$c.lmp" -var data_file "$data" -var dump_file "$dump" \
      -in in.granular.lmp
  done
  cp "$scratch/$c.ref.data" "$fixtures/data/$c.data"
  python3 fixture_tools.py fixture "$c" "$scratch/$c.ref.dump" "$scratch/$c.twin.dump" \
    "$scratch/$c.ref.data" "$fixtures/$c.txt.tmp" --lammps-version "$version"
  mv "$fixtures/$c.txt.tmp" "$fixtures/$c.txt"
  echo "   $(grep -c '^frame ' "$fixtures/$c.txt") frames, $(du -h "$fixtures/$c.txt" | cut -f1)" >&2
done
