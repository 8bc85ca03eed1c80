# The pipelines users run.

# figures of study $1 (every single-study figure its kind allows)
study_figs = $(foreach f,$(call figs_of,$1),$(RUNS)/$1/figures/$f.png)

# make demo: the demo study end to end, a handful of figures and the exponents beside the
# paper's. Minutes on a laptop (configs/demo: a small bed).
DEMO_FIGS := setup series spectrum events size-duration waiting productivity omori bath
demo: $(DEMO_FIGS:%=$(RUNS)/demo/figures/%.png) $(RUNS)/demo/exponents.txt
	@cat $(RUNS)/demo/exponents.txt
	@echo "demo: figures in $(RUNS)/demo/figures/ (PNG and PDF); tables in $(RUNS)/demo/tables/"

# make ci-pipeline: the ci study (a few hundred grains, seconds) through every stage to every
# figure; pipelines/check-ci.sh then checks the files, not just the exit codes.
.PHONY: ci-pipeline test-pipeline synthetic-figures paper paper-estimate runs-clean
CI_FILES = $(call study_figs,ci) $(RUNS)/ci/exponents.txt $(RUNS)/ci/r1/sheared.txt
ci-pipeline: $(CI_FILES)
	@cat $(RUNS)/ci/exponents.txt
	pipelines/check-ci.sh $(RUNS)/ci $(BIN)
# The incremental-rebuild checks (make -q / -n) on top of a finished ci pipeline.
test-pipeline: ci-pipeline
	pipelines/check-incremental.sh "$(MAKE) --no-print-directory" $(CI_FILES)

# Figures of the synthetic study (no simulation: seconds).
synthetic-figures: $(call study_figs,synthetic) $(call study_figs,synthetic-etas) \
  $(SYNTH_MULTI:%=$(RUNS)/synthetic/figures/%.png) $(RUNS)/synthetic/exponents.txt $(RUNS)/synthetic-etas/exponents.txt
	@cat $(RUNS)/synthetic/exponents.txt $(RUNS)/synthetic-etas/exponents.txt

# make paper: every figure of the paper at full size (see README for the expected cost), and
# every study's exponents beside the paper's in one table (text and HDF5).
$(RUNS)/paper/exponents-all.txt $(RUNS)/paper/exponents-all.h5 &: $(foreach s,$(PAPER_STAT_STUDIES),$(RUNS)/$s/stats.h5 $(call spectrum_of,$s)) $(BIN)/gs-exponents
	@mkdir -p $(RUNS)/paper
	$(ANALYSE) $(BIN)/gs-exponents -i $(foreach s,$(PAPER_STAT_STUDIES),$(RUNS)/$s/stats.h5) --study $(PAPER_STAT_STUDIES) \
	  --spectrum $(foreach s,$(PAPER_STAT_STUDIES),$(call spectrum_of,$s)) -o $(RUNS)/paper/exponents-all.h5 --table $(RUNS)/paper/exponents-all.txt $(Q)
paper: $(PAPER_FIGS:%=$(RUNS)/paper/figures/%.png) $(foreach s,$(PAPER_STAT_STUDIES),$(RUNS)/$s/exponents.txt) $(RUNS)/paper/exponents-all.txt
	@cat $(RUNS)/paper/exponents-all.txt
	@echo "paper: figures in $(RUNS)/paper/figures/; every study's exponents in $(RUNS)/paper/exponents-all.{txt,h5}"

# make paper-smoke: before days of make paper, every DEM study of it at full size (N = 7770,
# the study's own configs) as one replica pulled SMOKE_FRACTION of its distance (10 s of the
# base's 500 s), to the figures that need no catalog (setup, series, spectrum; transition,
# spectra) in $(RUNS)/smoke. It runs every pack, relax and shear of make paper at its real
# size (58 min with -j2 on a 2-core machine; relax dominates), so a study that cannot pack, relax or shear
# fails here, not after a day. Too short for a catalog: the statistics and their figures are
# what make test-pipeline checks at ci size.
SMOKE_FRACTION ?= 0.02
PAPER_DEM_STUDIES = $(foreach s,$(PAPER_STUDIES),$(if $($s.sim),,$s))
SMOKE_FILES = $(foreach s,$(PAPER_DEM_STUDIES),$(foreach f,$(SIM_FIGS:events=),$(RUNS)/$s/figures/$f.png) $(RUNS)/$s/r1/sheared.txt) \
  $(RUNS)/paper/figures/transition.png $(RUNS)/paper/figures/spectra.png
.PHONY: paper-smoke paper-smoke-files
paper-smoke:
	$(MAKE) --no-print-directory RUNS=$(RUNS)/smoke PAPER_R=1 SHEAR_FRACTION=$(SMOKE_FRACTION) paper-smoke-files
	@echo "paper-smoke: every study of make paper packed, relaxed and sheared at full size: $(RUNS)/smoke/"
paper-smoke-files: $(SMOKE_FILES)

# Remove the outputs of the pipelines (never the configs).
runs-clean:
	rm -rf $(RUNS)

# make check-configs: every study's every stage config is read by its tool (unknown keys and
# bad values are usage errors, exit 1). Inputs point at a missing file, so a tool that
# accepted its options stops with exit 2 (bad input); gs-pack and gs-synth have no input: gs-pack
# packs the study's own bed (milliseconds even at 7770 disks; a fixed count would not fit every
# study's box), gs-synth makes 10 events.
CHECK_TMP := build/check-configs
define CHECK_STUDY
.PHONY: check-config-$1
check-config-$1: $(TOOLS)
	@mkdir -p $(CHECK_TMP)
	@$(if $(filter synthetic,$($1.kind)),\
	  $(BIN)/gs-synth $(call cfgargs,$1,synth) --events 10 -q -o $(CHECK_TMP)/$1.h5,\
	  $(BIN)/gs-pack $(call cfgargs,$1,pack) -q -o $(CHECK_TMP)/$1.h5; \
	  pipelines/expect-exit.sh 2 $(BIN)/gs-relax $(call cfgargs,$1,relax) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5; \
	  pipelines/expect-exit.sh 2 $(BIN)/gs-shear $(call cfgargs,$1,shear) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5 --state-out $(CHECK_TMP)/y.h5; \
	  pipelines/expect-exit.sh 2 $(BIN)/gs-spectrum $(call cfgargs,$1,spectrum) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5; \
	  pipelines/expect-exit.sh 2 $(BIN)/gs-events $(call cfgargs,$1,events) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5)
	@pipelines/expect-exit.sh 2 $(BIN)/gs-shuffle $(call cfgargs,$1,shuffle) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5
	@pipelines/expect-exit.sh 2 $(BIN)/gs-stats $(call cfgargs,$1,stats) -q -i $(CHECK_TMP)/none.h5 -o $(CHECK_TMP)/x.h5
	@echo "check-configs: $1 ok"
endef
$(foreach s,$(STUDIES),$(eval $(call CHECK_STUDY,$s)))
.PHONY: check-configs
check-configs: $(STUDIES:%=check-config-%)
