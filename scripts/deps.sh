#!/usr/bin/env bash
# Installs the Debian packages granseis builds and runs with, if any is missing.
# Idempotent: a machine that has them all installs nothing. `--force` re-checks with apt.
# Called by the Makefile before the first compile (through build/.deps-ok) and by `make deps`.
set -euo pipefail

# package : file that proves it is installed
need=(
  "g++:/usr/bin/g++"
  "make:/usr/bin/make"
  "libeigen3-dev:/usr/include/eigen3/Eigen/Core"
  "libhdf5-dev:/usr/include/hdf5/serial/hdf5.h"
  "hdf5-tools:/usr/bin/h5dump"
  "libfftw3-dev:/usr/include/fftw3.h"
  "libcli11-dev:/usr/include/CLI/CLI.hpp"
  "libgtest-dev:/usr/lib/x86_64-linux-gnu/libgtest.a"
  "libssl-dev:/usr/include/openssl/evp.h"
  "gnuplot-nox:/usr/bin/gnuplot"
)
[ "${GRANSEIS_WITH_LAMMPS:-0}" = 1 ] && need+=("lammps:/usr/bin/lmp" "openmpi-bin:/usr/bin/mpirun")

missing=()
for entry in "${need[@]}"; do
  pkg=${entry%%:*}; file=${entry#*:}
  [ -e "$file" ] || missing+=("$pkg")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "deps: installing ${missing[*]}" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
