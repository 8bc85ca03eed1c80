# Fuzzing (libFuzzer, clang-14): not part of `make test`.
#
#   make fuzz                     build, make seed corpora, run each harness FUZZ_SECONDS (60 s)
#   make fuzz FUZZ_SECONDS=600    longer runs
#   make fuzz-build               only build build/fuzz/fuzz_*
#   make fuzz-corpus              only (re)make the seed corpora from real tool outputs
#   make fuzz-triage              classify the reproducers in build/fuzz/artifacts/
#   make fuzz-sweep               damage every seed systematically (zeroed windows, cuts)
#
# Harnesses live in tests/fuzz/ (see its README.md). The library objects they need are
# rebuilt with clang under -fsanitize=fuzzer-no-link,address,undefined into build/fuzz/; libhdf5
# itself is the system's, not instrumented (ASan still sees its heap via malloc/free). Crash
# reproducers land in build/fuzz/artifacts/; the corpora grow in build/fuzz/corpus/<harness>/
# (never committed: make-corpus.sh regenerates the seeds from bin/gs-* outputs).

FUZZ_CXX ?= clang++-14
FUZZ_SECONDS ?= 60
FUZZ_FLAGS ?=
FUZZ_DIR := build/fuzz
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=undefined
FUZZ_CXXFLAGS := $(CXXSTD) -O1 -g -fno-omit-frame-pointer $(FPFLAGS) $(WARN) -fopenmp $(FUZZ_SAN) -MMD -MP
# Only what the harnesses reach: the shared frame, the HDF5 layer and the catalog/series readers.
FUZZ_LIB_SRCS := $(wildcard lib/core/*.cpp lib/io/*.cpp lib/cli/*.cpp) \
                 lib/seismic/catalog_file.cpp lib/seismic/series_events.cpp lib/seismic/events.cpp
FUZZ_LIB_OBJS := $(FUZZ_LIB_SRCS:%.cpp=$(FUZZ_DIR)/%.o)
FUZZ_HARNESSES := $(patsubst tests/fuzz/%.cpp,%,$(wildcard tests/fuzz/fuzz_*.cpp))
FUZZ_BINS := $(FUZZ_HARNESSES:%=$(FUZZ_DIR)/%)
# libFuzzer runs in fork mode (-fork=1: one child at a time; the machine is shared) and goes
# on past crashes, hangs and OOMs, keeping each reproducer in build/fuzz/artifacts/: libhdf5
# 1.10 itself crashes and hangs on many corrupt files, and one such input must not end the
# run. Afterwards triage.sh sorts the reproducers into "inside libhdf5" and "in granseis";
# `make fuzz` fails only on the latter.
FUZZ_RUN_OPTS := -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -timeout=10 \
                 -rss_limit_mb=2048 -malloc_limit_mb=8192 -print_final_stats=1
# allocator_may_return_null: a huge malloc inside libhdf5 fails as it does in production
# (HDF5 then returns an error) instead of aborting; operator new still aborts, so a huge
# allocation in our own code is still a finding. libhdf5's own error-path leaks are
# suppressed (tests/fuzz/lsan.supp).
FUZZ_ENV := ASAN_OPTIONS=allocator_may_return_null=1:detect_stack_use_after_return=1 \
            LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp UBSAN_OPTIONS=print_stacktrace=1

.PHONY: fuzz fuzz-build fuzz-corpus fuzz-sweep fuzz-triage
fuzz-build: $(FUZZ_BINS) $(FUZZ_DIR)/make_seeds

$(FUZZ_DIR)/%.o: %.cpp | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(FUZZ_CXX) $(CPPFLAGS) $(FUZZ_CXXFLAGS) -fsanitize=fuzzer-no-link -c $< -o $@

$(FUZZ_DIR)/fuzz_%: $(FUZZ_DIR)/tests/fuzz/fuzz_%.o $(FUZZ_LIB_OBJS)
	$(FUZZ_CXX) -fsanitize=fuzzer $(FUZZ_SAN) -fopenmp $^ $(HDF5_LIBS) -lcrypto -lm -o $@

# The seed writer is an ordinary program (no fuzzer main) built from the same objects.
$(FUZZ_DIR)/make_seeds: $(FUZZ_DIR)/tests/fuzz/make_seeds.o $(FUZZ_LIB_OBJS)
	$(FUZZ_CXX) $(FUZZ_SAN) -fopenmp $^ $(HDF5_LIBS) -lcrypto -lm -o $@

fuzz-corpus: $(FUZZ_DIR)/make_seeds $(BIN)/gs-synth $(BIN)/gs-shuffle $(BIN)/gs-events $(BIN)/gs-spectrum
	tests/fuzz/make-corpus.sh $(FUZZ_DIR) $(BIN)

# One harness after the other, FUZZ_SECONDS each; then the reproducers are triaged. (In fork
# mode libFuzzer exits non-zero when it kept any reproducer; a run counts as complete when
# it reached its time limit.)
fuzz: fuzz-build fuzz-corpus
	@mkdir -p $(FUZZ_DIR)/artifacts
	@for h in $(FUZZ_HARNESSES); do \
	  echo "== $$h ($(FUZZ_SECONDS) s)"; \
	  mkdir -p $(FUZZ_DIR)/corpus/$$h; \
	  rc=0; $(FUZZ_ENV) $(FUZZ_DIR)/$$h $(FUZZ_RUN_OPTS) -max_total_time=$(FUZZ_SECONDS) \
	    -artifact_prefix=$(FUZZ_DIR)/artifacts/$$h- \
	    $$(test -f tests/fuzz/$$h.dict && echo -dict=tests/fuzz/$$h.dict) $(FUZZ_FLAGS) \
	    $(FUZZ_DIR)/corpus/$$h $(FUZZ_DIR)/seeds/$$h > $(FUZZ_DIR)/$$h.log 2>&1 || rc=$$?; \
	  grep -E '^#[0-9]+: ' $(FUZZ_DIR)/$$h.log | tail -1; \
	  if ! grep -q 'INFO: fuzzed for' $(FUZZ_DIR)/$$h.log; then echo "$$h stopped early (exit $$rc): see $(FUZZ_DIR)/$$h.log"; exit 1; fi; \
	done
	@$(MAKE) --no-print-directory fuzz-triage

# Exit 1 if any reproducer fails in granseis code rather than inside libhdf5.
fuzz-triage:
	@fail=0; for h in $(FUZZ_HARNESSES); do \
	  set -- $(FUZZ_DIR)/artifacts/$$h-*; [ -e "$$1" ] || { echo "$$h: no reproducers"; continue; }; \
	  tests/fuzz/triage.sh $(FUZZ_DIR)/$$h "$$@" > $(FUZZ_DIR)/$$h.triage || fail=1; \
	  echo "$$h: $$(tail -1 $(FUZZ_DIR)/$$h.triage) (list: $(FUZZ_DIR)/$$h.triage)"; \
	done; exit $$fail

# Every seed with a zeroed 64-byte window / a cut at every FUZZ_STRIDE-th byte.
FUZZ_STRIDE ?= 256
fuzz-sweep: fuzz-build fuzz-corpus
	tests/fuzz/sweep.sh $(FUZZ_DIR) $(FUZZ_STRIDE)

-include $(FUZZ_LIB_OBJS:.o=.d) $(patsubst %.cpp,$(FUZZ_DIR)/%.d,$(wildcard tests/fuzz/*.cpp))
