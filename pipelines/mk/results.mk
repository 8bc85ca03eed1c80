# make results: docs/results.md, its figures and its tables from what results/ holds (the base
# case's committed catalog and series excerpts, results/README.md) - analysis only, never a
# simulation, so the page cannot drift from the data:
#   results/base/catalog.h5 -> gs-shuffle (the paper's model and whole-event) -> gs-stats ->
#   gs-exponents (both null models) -> figures/*.gp (pipelines/draw.sh) -> docs/results/*.png
#   and pipelines/results_page.py fills docs/results.md.in -> docs/results.md.
# Every random stage has a fixed seed (below; recorded in its output and read onto the page).
# Each output depends on its inputs, its config and the binary that makes it; a figure on its
# tables and scripts; the page on the numbers it prints and its template. The shuffles also
# depend on this file (their seeds and count are set here); a seed, count or RESULTS_STUDY
# given on the command line is not a file change: use a fresh RESULTS_BUILD.
# pipelines/check-results.sh runs all of it on a stand-in results folder (make test-results,
# part of make test).

RESULTS ?= results
RESULTS_BUILD ?= build/results
RESULTS_PAGE ?= docs/results.md
RESULTS_FIGS ?= $(patsubst %/,%,$(dir $(RESULTS_PAGE)))/results
# The study whose analysis configs (shuffle.toml, stats.toml) and S_c the base case uses.
RESULTS_STUDY ?= paper
# Seeds: gs-stats, and each null model's gs-shuffle (distinct, so that the two ensembles are
# independent draws: with one seed both models would permute the sizes alike).
RESULTS_SEED ?= 1
RESULTS_SEED_PAPER ?= 1
RESULTS_SEED_WHOLE_EVENT ?= 2
# Members per null model. The study's shuffle.toml says 100 (the paper's figures), but a rank
# p-value's resolution is 1/(K+1): at 2 600 s the Omori test sat on 1/101, the smallest value
# 100 members can give. 1 000 costs ~3 s per model here.
RESULTS_SHUFFLES ?= 1000
RESULTS_MODELS := paper whole-event
results_seed.paper = $(RESULTS_SEED_PAPER)
results_seed.whole-event = $(RESULTS_SEED_WHOLE_EVENT)
RB := $(RESULTS_BUILD)

# The committed inputs. A missing one is an error that names results/README.md, not a
# simulation: nothing here makes them.
RESULTS_INPUTS := $(RESULTS)/base/catalog.h5 $(RESULTS)/base/series.txt $(RESULTS)/base/zoom.txt \
  $(RESULTS)/base/spectrum.txt $(RESULTS)/fast/series.txt $(RESULTS)/fast/spectrum.txt
$(RESULTS_INPUTS):
	@echo "results: $@ is missing: make results analyses what $(RESULTS)/ holds (the layout: results/README.md)" >&2; exit 2

# What gs-info says of the catalog (count, replicas, Udot_c, time above it, span) and the
# exponents' quantity names and paper values: read by the page generator and the events figure.
$(RB)/catalog-info.txt: $(RESULTS)/base/catalog.h5 $(BIN)/gs-info
	@mkdir -p $(@D)
	$(BIN)/gs-info $< > $@
$(RB)/threshold.txt: $(RB)/catalog-info.txt
	awk '$$2 == "@threshold" { print $$4; f = 1 } END { if (!f) { print "results: no @threshold in $<" > "/dev/stderr"; exit 2 } }' $< > $@

define RESULTS_MODEL
$(RB)/$1/shuffles.h5: $(RESULTS)/base/catalog.h5 $(call cfgdeps,$(RESULTS_STUDY),shuffle) $(BIN)/gs-shuffle pipelines/mk/results.mk
	@mkdir -p $$(@D)
	$$(ANALYSE) $(BIN)/gs-shuffle $(call cfgargs,$(RESULTS_STUDY),shuffle) --count $(RESULTS_SHUFFLES) --model $1 --seed $(results_seed.$1) -i $$< -o $$@ $$(Q)
$(RB)/$1/stats.h5 $(STATS_TABLES:%=$(RB)/$1/tables/%.txt) &: $(RESULTS)/base/catalog.h5 $(RB)/$1/shuffles.h5 $(call cfgdeps,$(RESULTS_STUDY),stats) $(BIN)/gs-stats
	$$(ANALYSE) $(BIN)/gs-stats $(call cfgargs,$(RESULTS_STUDY),stats) --seed $(RESULTS_SEED) -i $(RESULTS)/base/catalog.h5 \
	  --shuffles $(RB)/$1/shuffles.h5 -o $(RB)/$1/stats.h5 --tables $(RB)/$1/tables $$(Q)
$(RB)/$1/shuffles-info.txt: $(RB)/$1/shuffles.h5 $(BIN)/gs-info
	$(BIN)/gs-info $$< > $$@
$(RB)/$1/stats-info.txt: $(RB)/$1/stats.h5 $(BIN)/gs-info
	$(BIN)/gs-info $$< > $$@
$(RB)/$1/tables/events.txt: $(RESULTS)/base/catalog.h5 $(BIN)/gs-export
	@mkdir -p $$(@D)
	$$(ANALYSE) $(BIN)/gs-export catalog -i $$< -o $$@ --s-c $(call sc,$(RESULTS_STUDY)) $$(Q)
$(RB)/$1/tables/events_shuffled.txt: $(RB)/$1/shuffles.h5 $(BIN)/gs-export
	@mkdir -p $$(@D)
	$$(ANALYSE) $(BIN)/gs-export catalog -i $$< -o $$@ --s-c $(call sc,$(RESULTS_STUDY)) --member 0 $$(Q)
endef
$(foreach m,$(RESULTS_MODELS),$(eval $(call RESULTS_MODEL,$m)))

# Both null models side by side: gs-exponents reads one stats file per model (the catalog's
# own exponents are the same in both; the shuffled ones and the tests are not).
$(RB)/exponents.txt $(RB)/exponents.h5 &: $(RESULTS_MODELS:%=$(RB)/%/stats.h5) $(BIN)/gs-exponents
	$(ANALYSE) $(BIN)/gs-exponents -i $(RESULTS_MODELS:%=$(RB)/%/stats.h5) --study $(RESULTS_MODELS:%=%-shuffle) \
	  -o $(RB)/exponents.h5 --table $(RB)/exponents.txt $(Q)
$(RB)/exponents-info.txt: $(RB)/exponents.h5 $(BIN)/gs-info
	$(BIN)/gs-info $< > $@

# --- figures ---------------------------------------------------------------------------------
# $(call RESULTS_FIG,name,script,gnuplot variables,tables): docs/results/NAME.png, drawn by
# figures/SCRIPT.gp (PNG and PDF into $(RB)/figures/, the PNG copied beside the page).
RESULTS_FIG_FILES :=
define RESULTS_FIG
$(RESULTS_FIGS)/$1.png: figures/$2.gp $(FIGDEPS) $4
	@mkdir -p $$(@D) $(RB)/figures
	pipelines/draw.sh $(RB)/figures/$1 figures/$2.gp "out='$(RB)/figures/$1'; $3" $4
	cp $(RB)/figures/$1.png $$@
RESULTS_FIG_FILES += $(RESULTS_FIGS)/$1.png
endef

rbase := $(RESULTS)/base
rfast := $(RESULTS)/fast
rtab = $(RB)/$1/tables
# One figure per null model where the figure draws shuffled catalogs: NAME (the paper's
# shuffle, as in the paper) and NAME-whole-event.
rsuffix = $(if $(filter paper,$1),,-$1)
# Panel labels of the slow/fast pair: the studies' labels, as make paper's spectra figure
# (transition.gp prints the speed from the series header itself).
RESULTS_LABEL_BASE ?= $(paper.label)
RESULTS_LABEL_FAST ?= $(paper-fast.label)
RESULTS_PAIR_LABELS = lab1='$(RESULTS_LABEL_BASE)'; lab2='$(RESULTS_LABEL_FAST)'
$(eval $(call RESULTS_FIG,transition,transition,n=2; run1='$(rbase)'; run2='$(rfast)'; $(RESULTS_PAIR_LABELS),$(rbase)/series.txt $(rfast)/series.txt))
$(eval $(call RESULTS_FIG,spectra,spectra,n=2; run1='$(rbase)'; run2='$(rfast)'; $(RESULTS_PAIR_LABELS),$(rbase)/spectrum.txt $(rfast)/spectrum.txt))
$(eval $(call RESULTS_FIG,events,events,run='$(rbase)'; tables='$(call rtab,paper)'; udot=$$$$(cat $(RB)/threshold.txt),\
  $(rbase)/zoom.txt $(rbase)/series.txt $(call rtab,paper)/events.txt $(RB)/threshold.txt))
# The tables of an analysis figure: figures.mk's fig_tables.NAME, moved to model $2's tables.
rfig_tables = $(subst $(RUNS)/@/tables,$(call rtab,$2),$(call fig_tables.$1,@))
$(foreach f,size-duration waiting,$(eval $(call RESULTS_FIG,$f,$f,tables='$(call rtab,paper)',$(call rfig_tables,$f,paper))))
$(foreach m,$(RESULTS_MODELS),$(foreach f,ratio correlation productivity omori bath,\
  $(eval $(call RESULTS_FIG,$f$(call rsuffix,$m),$f,tables='$(call rtab,$m)',$(call rfig_tables,$f,$m)))))

# --- the page ----------------------------------------------------------------------------------
# docs/results.md from its template: every number from the files above (results_page.py); the
# figures are linked, not inputs (redrawing one does not rewrite the page), but each must exist.
RESULTS_PAGE_INPUTS := $(RB)/catalog-info.txt $(RB)/exponents.txt $(RB)/exponents-info.txt \
  $(RESULTS_MODELS:%=$(RB)/%/tables/summary.txt) $(RESULTS_MODELS:%=$(RB)/%/shuffles-info.txt) $(RESULTS_MODELS:%=$(RB)/%/stats-info.txt) \
  $(rbase)/series.txt $(rbase)/zoom.txt $(rbase)/spectrum.txt $(rfast)/series.txt $(rfast)/spectrum.txt
$(RESULTS_PAGE): docs/results.md.in pipelines/results_page.py $(RESULTS_PAGE_INPUTS) | $(RESULTS_FIG_FILES)
	@mkdir -p $(@D)
	python3 pipelines/results_page.py --template docs/results.md.in --build $(RB) --results $(RESULTS) \
	  --figures $(RESULTS_FIGS) -o $@

.PHONY: results
results: $(RESULTS_FIG_FILES) $(RESULTS_PAGE)
	@echo "results: $(RESULTS_PAGE) and $(words $(RESULTS_FIG_FILES)) figures in $(RESULTS_FIGS)/ from $(RESULTS)/ (analysis in $(RB)/)"

# make test-results: all of the above on a stand-in (pipelines/check-results.sh, ~30 s).
.PHONY: test-results
test-results: $(TOOLS)
	pipelines/check-results.sh "$(MAKE) --no-print-directory"
