#!/usr/bin/env bash
# Regenerate the rigid-body LAMMPS fixtures (tests/lammps/rigid/README.md):
#   tests/lammps/rigid/regenerate.sh [CASE ...]   (default: rigid_hit rigid_pile)
# Needs /usr/bin/lmp (apt-get install -y lammps) and python3. Each case runs twice (reference
# and a twin perturbed by 1e-15), a few seconds on one core; dumps go to build/lammps-rigid/.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
lmp="${LMP:-lmp}"
scratch="$root/build/lammps-rigid"
command -v "$lmp" >/dev/null || { echo "regenerate.sh: '$lmp' not found (apt-get install -y lammps)" >&2; exit 2; }
version="$("$lmp" -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - //p' | head -n1)"
version="$version (Debian package lammps $(dpkg-query -W -f='${Version}' lammps 2>/dev/null || echo unknown))"
[ $# -gt 0 ] && cases=("$@") || cases=(rigid_hit rigid_pile)
mkdir -p "$scratch" "$here/fixtures"
for c in "${cases[@]}"; do
  python3 "$here/rigid.py" case "$c" "$scratch/$c.lmp"
  for v in ref twin; do
    python3 "$here/rigid.py" data "$c" "$scratch/$c.$v.data" $([ $v = twin ] && echo --perturb)
    rm -f "$scratch/$c.$v.dump"
    (cd "$scratch" && "$lmp" -nocite -screen none -log "$c.$v.log" -var case_file "$c.lmp" \
       -var data_file "$c.$v.data" -var dump_file "$c.$v.dump" -in "$here/in.rigid.lmp")
  done
  python3 "$here/rigid.py" fixture "$c" "$scratch/$c.ref.dump" "$scratch/$c.twin.dump" \
    "$here/fixtures/$c.txt.tmp" --lammps-version "$version"
  mv "$here/fixtures/$c.txt.tmp" "$here/fixtures/$c.txt"
  echo "$c: $(grep -c '^frame ' "$here/fixtures/$c.txt") frames, twin drift $(sed -n 's/^twin_drift //p' "$here/fixtures/$c.txt")" >&2
done
