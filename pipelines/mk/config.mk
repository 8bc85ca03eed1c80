# Knobs of every pipeline (override on the command line: make LAUNCH='srun -n1 -c2' ...).

# Prefix of every simulation command (gs-pack, gs-relax, gs-shear): empty locally; on a
# cluster e.g. LAUNCH='srun --exclusive -n1 -c$(THREADS) -t 2-00:00:00'.
LAUNCH ?=
# Prefix of the (cheap) analysis commands (gs-events ... gs-export); empty by default.
ANALYSE ?=
# OpenMP threads of gs-relax and gs-shear (results do not depend on it).
THREADS ?= 1
RUNS ?= runs
GNUPLOT ?= gnuplot
# -q on every tool unless VERBOSE=1.
VERBOSE ?=
Q := $(if $(VERBOSE),,-q)
# Rows of a plotted series after decimation (gs-export series, minmax).
SERIES_ROWS ?= 20000

# Stage configuration. A study's stage STAGE is configured by $(STUDY.dir)/STAGE.toml; a
# stage the study has no file for takes the analysis defaults $(STUDY.analysis)/STAGE.toml
# (default configs/analysis: events, shuffle, stats, spectrum). A study with a base
# (STUDY.base = another study) is an overlay: the base's STAGE.toml (else the analysis
# default) is the --config file and the study's own STAGE.toml (a few keys) becomes
# command-line options, which win over the config file; the tool still refuses unknown keys.
# No file at all means the tool's defaults.
#   $(call cfgdeps,STUDY,STAGE)  the files the stage depends on
#   $(call cfgargs,STUDY,STAGE)  the options that pass them
anacfg = $(wildcard $(or $($1.analysis),configs/analysis)/$2.toml)
owncfg = $(wildcard $($1.dir)/$2.toml)
basecfg = $(firstword $(if $($1.base),$(wildcard $($($1.base).dir)/$2.toml)) $(anacfg))
cfgdeps = $(if $($1.base),$(owncfg) $(basecfg),$(firstword $(owncfg) $(anacfg)))
cfgargs = $(if $($1.base),$(if $(basecfg),--config $(basecfg)) $(if $(owncfg),$(call overlayflags,$(owncfg))),$(if $(cfgdeps),--config $(cfgdeps)))
# The options of an overlay file, read once per make run (cached: every $(shell) costs).
overlayflags = $(if $(__flags_$1),,$(eval __flags_$1 := $(shell awk -f pipelines/toml-flags.awk $1)))$(__flags_$1)
# Replica numbers 1..R of study $1 (R <= 10000), without a shell per call.
NUMBERS := $(shell seq 1 10000)
replicas = $(wordlist 1,$(or $($1.R),1),$(NUMBERS))
# The study whose simulations study $1 analyses (itself unless it shares another's).
simof = $(or $($1.sim),$1)
# The value of KEY in study $1's STAGE config ($(call cfgvalue,STUDY,STAGE,KEY)): the study's own
# file wins over its base's; empty when neither sets it.
cfgvalue = $(shell cat $(if $($1.base),$(call basecfg,$1,$2) $(call owncfg,$1,$2),$(call cfgdeps,$1,$2)) /dev/null | awk -F= '/^[ \t]*$3[ \t]*=/ { v = $$2 } END { sub(/#.*/, "", v); gsub(/[ \t]/, "", v); print v }')
# The events threshold Udot_c [W] a study's gs-events uses (for drawing it), default 1e-6.
threshold_of = $(if $(__udot_$1),,$(eval __udot_$1 := $(or $(call cfgvalue,$1,events,threshold),1e-6)))$(__udot_$1)
# SHEAR_FRACTION (make paper-smoke): every gs-shear pulls this fraction of its configured
# distance (gs-shear --fraction). Not a file dependency: use it with a RUNS of its own
# (paper-smoke does).
SHEAR_FRACTION ?=
shear_fraction_args = $(if $(SHEAR_FRACTION),--fraction $(SHEAR_FRACTION))
