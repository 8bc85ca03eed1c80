# The base case's long replicas behind docs/results.md (issue 15; docs/results-runs.md).
# Not part of make paper or make test: days of CPU, run and continued a session at a time.
#   make results-run                    both replicas side by side to RESULTS_SEGMENTS segments
#   make results-run RESULTS_SEGMENTS=30  continue further (each segment is 100 s simulated)
#   make results-collect                join the finished segments into results/base/catalog.h5 & co.
# Replica 1 is loaded the paper's way, replica 2 fast (scripts/results-run.sh).
RESULTS_SEGMENTS ?= 20

.PHONY: results-run results-run-1 results-run-2 results-collect
results-run: results-run-1 results-run-2
results-run-1: $(TOOLS)
	scripts/results-run.sh 1 $(RESULTS_SEGMENTS) standard
results-run-2: $(TOOLS)
	scripts/results-run.sh 2 $(RESULTS_SEGMENTS) fast
results-collect: $(TOOLS)
	scripts/results-collect.sh
