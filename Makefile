# granseis — top-level build.
#
#   make            optimised build of every tool into bin/
#   make test       build and run the GoogleTest suite, then the ci pipeline from scratch
#                   (test-pipeline; the README's and CI's test command)
#   make asan       the same suite under AddressSanitizer + UBSan (build/asan)
#   make test-MOD   only the tests of one library module (core io cli dem scene seismic tools)
#   make deps       install the Debian packages the build needs (idempotent)
#   make demo       the README's main job: the demo case end to end
#   make bench      benchmarks (reports ratios, never gates)
#   make test-slurm the pipelines under a one-node Slurm on this machine (root; pipelines/slurm.mk)
#   make results    docs/results.md and its figures from results/ (analysis only; pipelines/mk/results.mk)
#
# Layout: lib/<module>/*.cpp -> build/<mode>/lib/<module>/*.o, one static library
# build/<mode>/libgranseis.a; tools/gs-<stage>.cpp -> bin/gs-<stage>;
# tests/<module>/*.cpp -> build/<mode>/tests/test_<module>.

SHELL := bash
.SHELLFLAGS := -eu -o pipefail -c
.DELETE_ON_ERROR:
.SUFFIXES:
MAKEFLAGS += --no-builtin-rules

MODE ?= release
BUILD := build/$(MODE)
BIN := bin

CXX ?= g++
ifeq ($(origin CXX),default)
CXX := g++
endif

HDF5_CFLAGS := -I/usr/include/hdf5/serial
HDF5_LIBS := -L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5
WARN := -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter
CPPFLAGS := -Ilib -isystem /usr/include/eigen3 -isystem /usr/include/hdf5/serial
# The version every tool records (scripts/code-version.sh: the last commit of lib/, tools/ and
# this file). Only provenance.o holds it, rebuilt whenever it changes.
GRANSEIS_VERSION := $(shell scripts/code-version.sh)
CXXSTD := -std=c++17
OPENMP := -fopenmp

# The CPU the release build targets. native: this machine's full ISA (AVX-512 on the Intel
# Xeon, about 9 % faster on the paper bed; AVX2 on the AMD EPYC); the results are the same
# bits on any ISA (no FMA contraction, see FPFLAGS), so only portability differs: build with
# ARCH=x86-64-v2 for binaries that must run on other (older) x86 CPUs, e.g. a cluster's
# compute nodes when building on a login node.
ARCH ?= native
ifeq ($(MODE),release)
OPT := -O3 -march=$(ARCH) -fno-math-errno -DNDEBUG
else ifeq ($(MODE),debug)
OPT := -O0 -g
else ifeq ($(MODE),asan)
OPT := -O1 -g -march=$(ARCH) -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined
SAN_LDFLAGS := -fsanitize=address,undefined
endif

# Floating-point results must not depend on the optimiser: no -ffast-math, no FMA contraction
# differences between the library and the tests.
FPFLAGS := -ffp-contract=off
CXXFLAGS := $(CXXSTD) $(OPT) $(FPFLAGS) $(WARN) $(OPENMP) -MMD -MP
LDFLAGS := $(SAN_LDFLAGS) $(OPENMP)
LDLIBS := $(HDF5_LIBS) -lfftw3 -lcrypto -lm

MODULES := core io cli dem scene seismic
LIB_SRCS := $(foreach m,$(MODULES),$(wildcard lib/$(m)/*.cpp))
LIB_OBJS := $(LIB_SRCS:%.cpp=$(BUILD)/%.o)
LIBA := $(BUILD)/libgranseis.a

TOOL_SRCS := $(wildcard tools/gs-*.cpp)
TOOLS := $(TOOL_SRCS:tools/%.cpp=$(BIN)/%)
# Tools of a non-release build go beside that build, so `make asan` never replaces bin/.
ifneq ($(MODE),release)
TOOLS := $(TOOL_SRCS:tools/%.cpp=$(BUILD)/bin/%)
endif

TEST_MODULES := $(filter $(MODULES) tools,$(notdir $(wildcard tests/*)))
TEST_BINS := $(foreach m,$(TEST_MODULES),$(BUILD)/tests/test_$(m))

DEPS_STAMP := build/.deps-ok

.PHONY: FORCE all tools test asan deps clean bench demo check-deps $(addprefix test-,$(TEST_MODULES))
all: tools
tools: $(TOOLS)

# --- dependencies --------------------------------------------------------------------------
# A cheap header/binary check; scripts/deps.sh installs what is missing via apt-get.
$(DEPS_STAMP): scripts/deps.sh
	@scripts/deps.sh
	@mkdir -p $(@D) && touch $@
deps:
	@scripts/deps.sh --force
	@mkdir -p build && touch $(DEPS_STAMP)

# --- library --------------------------------------------------------------------------------
# Objects depend on the compiler flags: `make ARCH=x86-64-v2` after a native build rebuilds
# everything, as it must. provenance.o alone depends on the version, so a commit of code
# relinks every tool (each records it) and a commit of anything else relinks none.
# The stamp is rewritten when the flags differ, at parse time rather than by a FORCE rule, so
# that `make -q` and `make -n` see it unchanged (a FORCE prerequisite makes every object, tool
# and pipeline output look out of date to them: pipelines/check-incremental.sh).
FLAGS_STAMP := $(BUILD)/compile-flags.txt
COMPILE_FLAGS := $(CXX) $(CXXFLAGS)
$(shell mkdir -p $(BUILD) && { echo '$(COMPILE_FLAGS)' | cmp -s - $(FLAGS_STAMP) || echo '$(COMPILE_FLAGS)' > $(FLAGS_STAMP); })

# The version's stamp, rewritten at parse time like the flags'.
VERSION_STAMP := $(BUILD)/version.txt
$(shell mkdir -p $(BUILD) && { echo '$(GRANSEIS_VERSION)' | cmp -s - $(VERSION_STAMP) || echo '$(GRANSEIS_VERSION)' > $(VERSION_STAMP); })
$(BUILD)/lib/io/provenance.o: $(VERSION_STAMP)
$(BUILD)/lib/io/provenance.o: CPPFLAGS += -DGRANSEIS_VERSION='"$(GRANSEIS_VERSION)"'

$(BUILD)/%.o: %.cpp $(FLAGS_STAMP) | $(DEPS_STAMP)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c $< -o $@

$(LIBA): $(LIB_OBJS)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

# --- tools ----------------------------------------------------------------------------------
$(BIN)/gs-%: $(BUILD)/tools/gs-%.o $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) $< $(LIBA) $(LDLIBS) -o $@
$(BUILD)/bin/gs-%: $(BUILD)/tools/gs-%.o $(LIBA)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS) $< $(LIBA) $(LDLIBS) -o $@

# Tool objects are kept (make would delete them as intermediates and rebuild them on the next
# run, relinking every tool and so re-running every pipeline stage that depends on one).
.SECONDARY: $(TOOL_SRCS:tools/%.cpp=$(BUILD)/tools/%.o)

# --- tests ----------------------------------------------------------------------------------
# Each module's tests link only the library objects they need (their module and those below
# it), so one module's work in progress cannot break another module's test build.
deps_core :=
deps_io := core
deps_cli := core io
deps_dem := core io
deps_scene := core io dem
deps_seismic := core io
deps_tools := core io cli dem scene seismic
module_objs = $(filter $(foreach d,$(1) $(deps_$(1)),$(BUILD)/lib/$(d)/%),$(LIB_OBJS))

define TEST_RULE
$(BUILD)/tests/test_$(1): $$(patsubst %.cpp,$(BUILD)/%.o,$$(wildcard tests/$(1)/*.cpp)) $$(call module_objs,$(1))
	@mkdir -p $$(@D)
	$$(CXX) $$(LDFLAGS) $$^ -lgtest_main -lgtest -pthread $$(LDLIBS) -o $$@
test-$(1): $(BUILD)/tests/test_$(1) $(if $(filter tools,$(1)),$(TOOLS))
	GRANSEIS_BIN=$(if $(filter release,$(MODE)),$(BIN),$(BUILD)/bin) $(BUILD)/tests/test_$(1) --gtest_brief=1
endef
$(foreach m,$(TEST_MODULES),$(eval $(call TEST_RULE,$(m))))

# `make test` runs every module's suite even when one fails (a suite's failures are its tests
# that ran and did not pass: --gtest_brief prints no failure count; a suite that exits non-zero
# with none, a crash, counts one), then, in release builds, the ci
# case end to end from nothing: make test-pipeline with its own empty RUNS, so every stage to
# every figure runs, pipelines/check-ci.sh checks the produced files and
# pipelines/check-incremental.sh the incremental rebuilds (20-40 s on 2 cores); it fails if
# any of these did; pipelines/check-smoke-plan.sh checks the plan of make paper-smoke (make
# -n), pipelines/check-draw.sh the placeholder of a figure whose table is empty,
# pipelines/check-results.sh make results on a stand-in (figures, the page's numbers
# against the analysis outputs, incremental redraws; ~30 s). flock
# serialises two `make test` of one tree (the incremental checks touch shared sources); the
# pipeline's directory is removed when it passes, kept when it fails.
test: $(TEST_BINS) $(TOOLS)
	@fail=0; total_pass=0; total_fail=0; \
	for t in $(TEST_BINS); do \
	  echo "== $$t"; \
	  if GRANSEIS_BIN=$(if $(filter release,$(MODE)),$(BIN),$(BUILD)/bin) $$t --gtest_brief=1 > $$t.log 2>&1; then rc=0; else rc=1; fail=1; fi; \
	  tail -n 40 $$t.log | grep -E '^\[  (FAILED|PASSED)|FAILED TEST|^\[==========\]' || true; \
	  p=$$(grep -oE '^\[  PASSED  \] [0-9]+' $$t.log | grep -oE '[0-9]+$$' || echo 0); \
	  ran=$$(grep -oE '^\[==========\] [0-9]+ tests? from [0-9]+ test suites? ran' $$t.log | grep -oE '^\[==========\] [0-9]+' | grep -oE '[0-9]+$$' || echo 0); \
	  f=$$((ran - p)); \
	  if [ $$f -eq 0 ] && [ $$rc -ne 0 ]; then f=1; fi; \
	  total_pass=$$((total_pass + p)); total_fail=$$((total_fail + f)); \
	  if [ -n "$$(grep -E 'FAILED|ERROR|Sanitizer' $$t.log | head -1)" ]; then grep -E '^\[  FAILED  \]|ERROR|Sanitizer|Failure' $$t.log | head -40; fi; \
	done; \
	echo "$$total_pass passed, $$total_fail failed"; \
	if [ $(MODE) = release ]; then \
	  echo "== make test-pipeline (the ci case from scratch)"; \
	  runs=$$(mktemp -d build/test-runs.XXXXXX); \
	  if flock build/.test-pipeline.lock $(MAKE) --no-print-directory RUNS=$$runs test-pipeline > $$runs.log 2>&1; then \
	    grep -E '^check-(ci|incremental): ' $$runs.log; rm -rf $$runs $$runs.log; \
	  else fail=1; tail -n 30 $$runs.log; echo "test-pipeline: FAILED (files in $$runs, log $$runs.log)"; fi; \
	  if ! pipelines/check-smoke-plan.sh "$(MAKE) --no-print-directory"; then fail=1; fi; \
	  if ! pipelines/check-draw.sh; then fail=1; fi; \
	  echo "== make test-results (make results on a stand-in results folder)"; \
	  if ! pipelines/check-results.sh "$(MAKE) --no-print-directory"; then fail=1; fi; \
	  echo "== make check-configs (every study's configs read by their tools)"; \
	  if $(MAKE) --no-print-directory check-configs > build/check-configs.log 2>&1; then \
	    echo "check-configs: $$(grep -c ' ok$$' build/check-configs.log) studies ok"; \
	  else fail=1; grep -v ' ok$$' build/check-configs.log | tail -n 20; echo "check-configs: FAILED"; fi; \
	fi; \
	exit $$fail

asan:
	$(MAKE) MODE=asan test

# --- pipelines, demo, bench -------------------------------------------------------------------
-include $(wildcard pipelines/*.mk)

clean:
	rm -rf build bin

-include $(LIB_OBJS:.o=.d) $(patsubst %.cpp,$(BUILD)/%.d,$(TOOL_SRCS) $(wildcard tests/*/*.cpp))
