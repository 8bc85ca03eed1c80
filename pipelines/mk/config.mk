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

# Stage configuration. A study's stage STAGE is configured by $(STUDY.dir)/STAGE.toml. A
# study with a base (STUDY.base = another study) is an overlay: the base's STAGE.toml is the
# --config file and the study's own STAGE.toml (a few keys) becomes command-line options,
# which win over the config file; the tool still refuses unknown keys. Missing files mean
# the tool's defaults.
#   $(call cfgdeps,STUDY,STAGE)  the files the stage depends on
#   $(call cfgargs,STUDY,STAGE)  the options that pass them
owncfg = $(wildcard $($1.dir)/$2.toml)
basecfg = $(if $($1.base),$(wildcard $($($1.base).dir)/$2.toml))
cfgdeps = $(owncfg) $(basecfg)
cfgargs = $(if $($1.base),$(if $(basecfg),--config $(basecfg)) $(if $(owncfg),$(shell awk -f pipelines/toml-flags.awk $(owncfg))),$(if $(owncfg),--config $(owncfg)))
# Replica numbers 1..R of study $1.
replicas = $(shell seq 1 $(or $($1.R),1))
# The study whose simulations study $1 analyses (itself unless it shares another's).
simof = $(or $($1.sim),$1)
