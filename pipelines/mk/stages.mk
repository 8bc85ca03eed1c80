# Stage rules of every study: pack -> relax -> shear (per replica) -> events -> shuffle ->
# stats (per study), plus the exports the figures draw. Each output depends on its inputs,
# its config files and the binary that makes it; simulations run through $(LAUNCH).

# = lib/seismic/stats_report.cpp stats_table_names() + summary (gs-stats writes every one, empty when skipped).
STATS_TABLES := sizes magnitudes duration interevent_tau interevent_tau_w ratio correlation size_rest \
  productivity_actual productivity_shuffled omori_actual omori_shuffled bath_actual \
  bath_shuffled summary

# gs-shear resumes from its checkpoint when an earlier run was interrupted (exit 5, e.g. a
# Slurm time limit): run make again and it continues where it stopped — but only a checkpoint
# of this very run (--resume-or-start: same binary version, config and relaxed.h5 content;
# lib/scene/shear_session.hpp). A checkpoint left by another config, input or binary is
# reported on stderr, removed, and the stage starts afresh.
define DEM_REPLICA
$(RUNS)/$1/r$2/packed.h5: $(call cfgdeps,$1,pack) $(BIN)/gs-pack
	@mkdir -p $$(@D)
	$$(LAUNCH) $(BIN)/gs-pack $(call cfgargs,$1,pack) --seed $2 -o $$@ $$(Q)
$(RUNS)/$1/r$2/relaxed.h5: $(RUNS)/$1/r$2/packed.h5 $(call cfgdeps,$1,relax) $(BIN)/gs-relax
	$$(LAUNCH) $(BIN)/gs-relax $(call cfgargs,$1,relax) --threads $$(THREADS) -i $$< -o $$@ $$(Q)
$(RUNS)/$1/r$2/series.h5 $(RUNS)/$1/r$2/final.h5 &: $(RUNS)/$1/r$2/relaxed.h5 $(call cfgdeps,$1,shear) $(BIN)/gs-shear
	$$(LAUNCH) $(BIN)/gs-shear $(call cfgargs,$1,shear) $$(call shear_fraction_args,$1) --threads $$(THREADS) --resume-or-start \
	  -i $$< -o $(RUNS)/$1/r$2/series.h5 --state-out $(RUNS)/$1/r$2/final.h5 $$(Q)
$(RUNS)/$1/r$2/spectrum.h5 $(RUNS)/$1/r$2/spectrum.txt &: $(RUNS)/$1/r$2/series.h5 $(call cfgdeps,$1,spectrum) $(BIN)/gs-spectrum
	$$(ANALYSE) $(BIN)/gs-spectrum $(call cfgargs,$1,spectrum) -i $$< -o $(RUNS)/$1/r$2/spectrum.h5 --table $(RUNS)/$1/r$2/spectrum.txt $$(Q)
$(RUNS)/$1/r$2/series.txt: $(RUNS)/$1/r$2/series.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export series -i $$< -o $$@ --columns t,force,vx,power,drive_x --max-rows $$(SERIES_ROWS) $$(Q)
$(RUNS)/$1/r$2/zoom.txt: $(RUNS)/$1/r$2/series.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export series -i $$< -o $$@ --columns t,power,vx --max-rows $$(SERIES_ROWS) $($1.zoom) $$(Q)
$(RUNS)/$1/r$2/setup.txt $(RUNS)/$1/r$2/setup.xyz $(RUNS)/$1/r$2/setup.dump &: $(RUNS)/$1/r$2/relaxed.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export state -i $$< -o $(RUNS)/$1/r$2/setup.txt --xyz $(RUNS)/$1/r$2/setup.xyz --lammps $(RUNS)/$1/r$2/setup.dump $$(Q)
$(RUNS)/$1/r$2/sheared.txt $(RUNS)/$1/r$2/sheared.xyz $(RUNS)/$1/r$2/sheared.dump &: $(RUNS)/$1/r$2/final.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export state -i $$< -o $(RUNS)/$1/r$2/sheared.txt --xyz $(RUNS)/$1/r$2/sheared.xyz --lammps $(RUNS)/$1/r$2/sheared.dump $$(Q)
endef

# The spectrum whose delta a study's exponents report (its simulations' first replica; none
# for a synthetic study).
spectrum_of = $(if $(filter synthetic,$($1.kind)),,$(RUNS)/$(call simof,$1)/r1/spectrum.h5)

# The series a study's catalog pools: one per replica of the study it takes its simulations
# from, in replica order (gs-events numbers replicas by input order).
series_of = $(foreach r,$(call replicas,$(call simof,$1)),$(RUNS)/$(call simof,$1)/r$r/series.h5)

define DEM_CATALOG
$(RUNS)/$1/catalog.h5: $(call series_of,$1) $(call cfgdeps,$1,events) $(BIN)/gs-events
	@mkdir -p $$(@D)
	$$(ANALYSE) $(BIN)/gs-events $(call cfgargs,$1,events) -i $(call series_of,$1) -o $$@ $$(Q)
endef

define SYNTH_CATALOG
$(RUNS)/$1/catalog.h5: $(call cfgdeps,$1,synth) $(BIN)/gs-synth
	@mkdir -p $$(@D)
	$$(ANALYSE) $(BIN)/gs-synth $(call cfgargs,$1,synth) --replicas $(or $($1.R),1) --seed 1 -o $$@ $$(Q)
endef

define ANALYSIS
$(RUNS)/$1/shuffles.h5: $(RUNS)/$1/catalog.h5 $(call cfgdeps,$1,shuffle) $(BIN)/gs-shuffle
	$$(ANALYSE) $(BIN)/gs-shuffle $(call cfgargs,$1,shuffle) --seed 1 -i $$< -o $$@ $$(Q)
$(RUNS)/$1/stats.h5 $(STATS_TABLES:%=$(RUNS)/$1/tables/%.txt) &: $(RUNS)/$1/catalog.h5 $(RUNS)/$1/shuffles.h5 $(call cfgdeps,$1,stats) $(BIN)/gs-stats
	$$(ANALYSE) $(BIN)/gs-stats $(call cfgargs,$1,stats) --seed 1 -i $(RUNS)/$1/catalog.h5 --shuffles $(RUNS)/$1/shuffles.h5 \
	  -o $(RUNS)/$1/stats.h5 --tables $(RUNS)/$1/tables $$(Q)
$(RUNS)/$1/tables/events.txt: $(RUNS)/$1/catalog.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export catalog -i $$< -o $$@ --s-c $(call sc,$1) $$(Q)
$(RUNS)/$1/tables/events_shuffled.txt: $(RUNS)/$1/shuffles.h5 $(BIN)/gs-export
	$$(ANALYSE) $(BIN)/gs-export catalog -i $$< -o $$@ --s-c $(call sc,$1) --member 0 $$(Q)
# The fitted exponents beside the paper's (gs-exponents only gathers: text and HDF5).
$(RUNS)/$1/exponents.txt $(RUNS)/$1/exponents.h5 &: $(RUNS)/$1/stats.h5 $(call spectrum_of,$1) $(BIN)/gs-exponents
	$$(ANALYSE) $(BIN)/gs-exponents -i $(RUNS)/$1/stats.h5 --study $1 $(if $(call spectrum_of,$1),--spectrum $(call spectrum_of,$1)) \
	  -o $(RUNS)/$1/exponents.h5 --table $(RUNS)/$1/exponents.txt $$(Q)
.PHONY: study-$1
study-$1: $(RUNS)/$1/exponents.txt $(RUNS)/$1/tables/events.txt $(RUNS)/$1/tables/events_shuffled.txt
endef

$(foreach s,$(STUDIES),\
  $(if $(filter synthetic,$($s.kind)),\
    $(eval $(call SYNTH_CATALOG,$s)),\
    $(if $($s.sim),,$(foreach r,$(call replicas,$s),$(eval $(call DEM_REPLICA,$s,$r))))\
    $(eval $(call DEM_CATALOG,$s)))\
  $(eval $(call ANALYSIS,$s)))

.PHONY: study-list
study-list:
	@$(foreach s,$(STUDIES),echo "study-$s	R=$(or $($s.R),1)	$(or $($s.sim),)	$($s.label)";)
