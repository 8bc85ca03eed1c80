#!/usr/bin/env bash
# Seed corpora for the fuzz harnesses, made fresh from real tool outputs (nothing binary is
# committed).   tests/fuzz/make-corpus.sh BUILD_DIR BIN_DIR   (pipelines/fuzz.mk calls it)
#
#   BUILD_DIR/seeds/fuzz_hdf5/    small granseis files of every analysis kind + a foreign one
#   BUILD_DIR/seeds/fuzz_config/  tool selector byte, argv lines, "%%", TOML config text
set -euo pipefail
build=$1 bin=$2
h5=$build/seeds/fuzz_hdf5 cfg=$build/seeds/fuzz_config
rm -rf "$h5" "$cfg" && mkdir -p "$h5" "$cfg"

"$build/make_seeds" "$h5"
"$bin/gs-events" -q -i "$h5/series.h5" -o "$h5/catalog-events.h5" --threshold 0.5
"$bin/gs-synth" -q --events 6 --seed 1 -o "$h5/catalog-independent.h5"
"$bin/gs-synth" -q --model etas --t-end 20 --seed 2 -o "$h5/catalog-etas.h5"
"$bin/gs-shuffle" -q -k 2 --seed 3 -i "$h5/catalog-independent.h5" -o "$h5/shuffles.h5"
"$bin/gs-spectrum" -q -i "$h5/series.h5" -o "$h5/spectrum.h5" --segment 32 --band-lo 1 --band-hi 40
# Truncated copies: the most common real corruption.
for f in catalog-independent series; do
  size=$(stat -c %s "$h5/$f.h5")
  head -c $((size / 2)) "$h5/$f.h5" > "$h5/$f-half.h5"
done

# Config seeds: byte 0 picks the option set (0 events, 1 shuffle, 2 synth, 3 spectrum).
seed() { printf "$1" > "$cfg/$2"; }
seed '\000-i\na.h5\n-o\nb.h5\n%%%%\nthreshold = 0.5\nchunk = 64\n' events
seed '\000-o\nb.h5\n%%%%\nin = ["a.h5", "b.h5"]\nthreshold = 1e-3\n' events-array
seed '\001-i\na.h5\n-o\nb.h5\n--seed\n7\n%%%%\ncount = 10\n' shuffle
seed '\001-i\na.h5\n%%%%\nout = "x.h5"\nseed = 18446744073709551615\nk = 3\n' shuffle-seed
seed '\002-o\nc.h5\n%%%%\nmodel = "etas"\nbeta = 2.5\ns-min = 1e-3\ns-max = 1e3\n[extra]\nx = 1\n' synth
seed '\002-o\nc.h5\n--rest\npareto\n%%%%\n# comment\nevents = 10 # trailing\nquiet = true\n' synth-flags
seed '\003-i\ns.h5\n-o\np.h5\n%%%%\nmode = "full"\nband-lo = 0.5\nband-hi = 50\n' spectrum
seed '\003-i\ns.h5\n-o\np.h5\n--help\n%%%%\n' help
echo "seeds: $(ls "$h5" | wc -l) HDF5 files ($(du -sk "$h5" | cut -f1) KiB), $(ls "$cfg" | wc -l) config inputs"
