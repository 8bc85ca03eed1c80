# Benchmarks (issue 6): granseis against LAMMPS on the paper's bed, a size sweep, the
# analysis tools. Reports, never gates; nothing here is part of `make test`.
#
#   make bench          full run (~20 min on the 2-core machine): bench/results/latest.{txt,json}
#   make bench-quick    fewer repetitions, smaller sweep (~5 min): bench/results/quick.{txt,json}
#   make bench-build    only the drivers build/release/bench/{dem_bench,series_gen}
#   make bench BENCH_FLAGS="--reps 5"    any bench/bench.py option (bench/bench.py --help)
#
# Drivers in bench/*.cpp link the release library (build/release/libgranseis.a). Cached beds
# and the big series/catalog files live in build/bench/ (ignored by git); results in
# bench/results/ (committed).

BENCH_BUILD := build/release/bench
BENCH_SRCS := $(wildcard bench/*.cpp)
BENCH_BINS := $(BENCH_SRCS:bench/%.cpp=$(BENCH_BUILD)/%)
BENCH_FLAGS ?=

.PHONY: bench bench-quick bench-build

bench-build: $(BENCH_BINS)

$(BENCH_BUILD)/%.o: bench/%.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(BENCH_BUILD)/%: $(BENCH_BUILD)/%.o build/release/libgranseis.a
	$(CXX) $(LDFLAGS) $< build/release/libgranseis.a $(LDLIBS) -o $@

# The drivers and the tools are always the release build, whatever MODE says.
bench: bench-check-mode $(BENCH_BINS) $(TOOLS)
	python3 bench/bench.py --out bench/results/latest $(BENCH_FLAGS)

bench-quick: bench-check-mode $(BENCH_BINS) $(TOOLS)
	python3 bench/bench.py --quick --out bench/results/quick $(BENCH_FLAGS)

.PHONY: bench-check-mode
bench-check-mode:
	@if [ "$(MODE)" != release ]; then echo "bench: run with MODE=release (the default)" >&2; exit 1; fi

# Keep the objects (make would delete them as intermediates and rebuild every time).
.SECONDARY: $(BENCH_BINS:%=%.o)

-include $(BENCH_BINS:%=%.d)
