# Figures: gnuplot scripts in figures/, one per figure of the paper. A figure depends only
# on the tables it draws and its scripts, so editing a script redraws, never re-simulates.
#
# Single-study figures are drawn for any study S into runs/S/figures/NAME.{png,pdf}:
#   make runs/demo/figures/size-duration.png
# Paper figures combine studies and land in runs/paper/figures/.

FIGDEPS := figures/common.gp pipelines/draw.sh figures/placeholder.gp
# pipelines/draw.sh OUT SCRIPT ARGS TABLES: gnuplot, or a placeholder naming an empty table.
export GNUPLOT

# Tables each single-study figure draws ($1 = study).
fig_tables.setup = $(RUNS)/$1/r1/setup.txt
fig_tables.series = $(RUNS)/$(call simof,$1)/r1/series.txt
fig_tables.spectrum = $(RUNS)/$(call simof,$1)/r1/spectrum.txt
fig_tables.events = $(RUNS)/$(call simof,$1)/r1/zoom.txt $(RUNS)/$(call simof,$1)/r1/series.txt $(RUNS)/$1/tables/events.txt
fig_tables.size-duration = $(RUNS)/$1/tables/events.txt $(RUNS)/$1/tables/duration.txt $(RUNS)/$1/tables/sizes.txt $(RUNS)/$1/tables/summary.txt
fig_tables.waiting = $(RUNS)/$1/tables/interevent_tau.txt $(RUNS)/$1/tables/interevent_tau_w.txt $(RUNS)/$1/tables/summary.txt
fig_tables.ratio = $(RUNS)/$1/tables/ratio.txt
fig_tables.correlation = $(RUNS)/$1/tables/events.txt $(RUNS)/$1/tables/size_rest.txt $(RUNS)/$1/tables/correlation.txt $(RUNS)/$1/tables/summary.txt
fig_tables.productivity = $(RUNS)/$1/tables/events.txt $(RUNS)/$1/tables/events_shuffled.txt \
  $(RUNS)/$1/tables/productivity_actual.txt $(RUNS)/$1/tables/productivity_shuffled.txt $(RUNS)/$1/tables/summary.txt
fig_tables.omori = $(RUNS)/$1/tables/omori_actual.txt $(RUNS)/$1/tables/omori_shuffled.txt
fig_tables.bath = $(RUNS)/$1/tables/events.txt $(RUNS)/$1/tables/events_shuffled.txt \
  $(RUNS)/$1/tables/bath_actual.txt $(RUNS)/$1/tables/bath_shuffled.txt
ANALYSIS_FIGS := size-duration waiting ratio correlation productivity omori bath
SIM_FIGS := setup series spectrum events
figs_of = $(if $(filter synthetic,$($1.kind)),$(ANALYSIS_FIGS),$(SIM_FIGS) $(ANALYSIS_FIGS))

define STUDY_FIG
$(RUNS)/$1/figures/$2.png $(RUNS)/$1/figures/$2.pdf &: figures/$2.gp $(FIGDEPS) $(call fig_tables.$2,$1)
	@mkdir -p $$(@D)
	pipelines/draw.sh $(RUNS)/$1/figures/$2 figures/$2.gp "out='$(RUNS)/$1/figures/$2'; run='$(RUNS)/$(call simof,$1)/r1'; tables='$(RUNS)/$1/tables'; label='$($1.label)'; udot=$(call threshold_of,$1)" $(call fig_tables.$2,$1)
endef
$(foreach s,$(STUDIES),$(foreach f,$(call figs_of,$s),$(eval $(call STUDY_FIG,$s,$f))))

# --- multi-study figures ------------------------------------------------------------------
# $(call MULTI_FIG,output name,script,studies,files per study (pattern with %=study)[,figset])
# draws $(RUNS)/FIGSET/figures/NAME.{png,pdf} (FIGSET default paper).
# The script gets n, and dir1..dirN (tables folders), run1..runN (first replicas), lab1..labN.
define MULTI_FIG
$(RUNS)/$(or $5,paper)/figures/$1.png $(RUNS)/$(or $5,paper)/figures/$1.pdf &: figures/$2.gp $(FIGDEPS) $(foreach s,$3,$(subst %,$s,$4))
	@mkdir -p $$(@D)
	pipelines/draw.sh $(RUNS)/$(or $5,paper)/figures/$1 figures/$2.gp "out='$(RUNS)/$(or $5,paper)/figures/$1'; n=$(words $3); $(foreach i,$(wordlist 1,$(words $3),$(NUMBERS)),dir$i='$(RUNS)/$(word $i,$3)/tables'; run$i='$(RUNS)/$(call simof,$(word $i,$3))/r1'; lab$i='$($(word $i,$3).label)';)" $(foreach s,$3,$(subst %,$s,$4))
endef

COMPARE_FILES := $(RUNS)/%/tables/duration.txt $(RUNS)/%/tables/sizes.txt $(RUNS)/%/tables/summary.txt
GROOVE_STUDIES := paper paper-groove-06 paper-groove-04 paper-groove-02
# name | script | studies | per-study files
PAPER_MULTI := transition spectra friction damping thresholds polydispersity groove \
  groove-waiting groove-correlation groove-productivity groove-omori groove-bath
$(eval $(call MULTI_FIG,transition,transition,paper paper-fast,$(RUNS)/%/r1/series.txt))
$(eval $(call MULTI_FIG,spectra,spectra,paper paper-fast,$(RUNS)/%/r1/spectrum.txt))
$(eval $(call MULTI_FIG,friction,compare-size,paper paper-mu-1-1 paper-mu-01-01 paper-mu-slider-05,$(COMPARE_FILES)))
$(eval $(call MULTI_FIG,damping,compare-size,paper paper-damp-half paper-damp-double,$(COMPARE_FILES)))
$(eval $(call MULTI_FIG,thresholds,compare-size,paper-udot-1e-7 paper paper-udot-1e-5,$(COMPARE_FILES)))
$(eval $(call MULTI_FIG,polydispersity,compare-size,paper-mono paper paper-poly-35-55 paper-poly-30-70,$(COMPARE_FILES)))
$(eval $(call MULTI_FIG,groove,compare-size,$(GROOVE_STUDIES),$(COMPARE_FILES)))
$(eval $(call MULTI_FIG,groove-waiting,compare-waiting,$(GROOVE_STUDIES),$(RUNS)/%/tables/interevent_tau.txt $(RUNS)/%/tables/interevent_tau_w.txt))
$(eval $(call MULTI_FIG,groove-correlation,compare-correlation,$(GROOVE_STUDIES),$(RUNS)/%/tables/correlation.txt))
$(eval $(call MULTI_FIG,groove-productivity,compare-productivity,$(GROOVE_STUDIES),$(RUNS)/%/tables/productivity_actual.txt $(RUNS)/%/tables/productivity_shuffled.txt))
$(eval $(call MULTI_FIG,groove-omori,compare-omori,paper-groove-06 paper-groove-04 paper-groove-02,$(RUNS)/%/tables/omori_actual.txt $(RUNS)/%/tables/omori_shuffled.txt))
$(eval $(call MULTI_FIG,groove-bath,compare-bath,$(GROOVE_STUDIES),$(RUNS)/%/tables/bath_actual.txt $(RUNS)/%/tables/bath_shuffled.txt))

# The comparison scripts on the synthetic pair (independent vs ETAS): seconds, no simulation.
SYNTH_PAIR := synthetic synthetic-etas
SYNTH_MULTI := compare-size compare-waiting compare-correlation compare-productivity compare-omori compare-bath
$(eval $(call MULTI_FIG,compare-size,compare-size,$(SYNTH_PAIR),$(COMPARE_FILES),synthetic))
$(eval $(call MULTI_FIG,compare-waiting,compare-waiting,$(SYNTH_PAIR),$(RUNS)/%/tables/interevent_tau.txt $(RUNS)/%/tables/interevent_tau_w.txt,synthetic))
$(eval $(call MULTI_FIG,compare-correlation,compare-correlation,$(SYNTH_PAIR),$(RUNS)/%/tables/correlation.txt,synthetic))
$(eval $(call MULTI_FIG,compare-productivity,compare-productivity,$(SYNTH_PAIR),$(RUNS)/%/tables/productivity_actual.txt $(RUNS)/%/tables/productivity_shuffled.txt,synthetic))
$(eval $(call MULTI_FIG,compare-omori,compare-omori,$(SYNTH_PAIR),$(RUNS)/%/tables/omori_actual.txt $(RUNS)/%/tables/omori_shuffled.txt,synthetic))
$(eval $(call MULTI_FIG,compare-bath,compare-bath,$(SYNTH_PAIR),$(RUNS)/%/tables/bath_actual.txt $(RUNS)/%/tables/bath_shuffled.txt,synthetic))

# Paper figures drawn from the base study alone (runs/paper/figures/NAME.png).
PAPER_SINGLE := setup events size-duration waiting ratio correlation productivity omori bath
PAPER_FIGS := $(PAPER_SINGLE) $(PAPER_MULTI)

# fig-NAME: one paper figure (and exactly what it needs).
$(foreach f,$(PAPER_FIGS),$(eval .PHONY: fig-$f)$(eval fig-$f: $(RUNS)/paper/figures/$f.png))
.PHONY: fig-list
fig-list:
	@$(foreach f,$(PAPER_FIGS),echo "fig-$f -> $(RUNS)/paper/figures/$f.{png,pdf}";)
