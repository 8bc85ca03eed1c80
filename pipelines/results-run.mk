# The base case's long replicas behind docs/results.md (issue 15; docs/results-runs.md).
# Not part of make paper or make test: days of CPU, run and continued a session at a time.
#   make results-run                    both replicas side by side, RESULTS_MORE (10) segments past
#                                       each one's last committed segment (100 s simulated each)
#   make results-run RESULTS_SEGMENTS=30  to segment 30 (a replica already there does nothing)
#   make results-fast                   the fast case (1 m/s) from replica 1's bed
#   make results-collect                join the finished segments into results/base/catalog.h5 & co.
#   make results-thresholds             part-3's series (RESULTS_STUDY_PART: the Omori look's
#                                       sample) cut at several Udot_c
#                                       (results/base/threshold-study.md; pipelines/threshold_study.py)
#   make results-threshold-grid         the same on 14 Udot_c, 20 shuffles each: how c(0) and
#                                       the fits wander from cut to cut (results/base/threshold-grid.md)
#   make results-bridges                part-2's series at the catalog's Udot_c with events joined
#                                       across rests that stay above 2e-5 ... 7e-5 W: what the
#                                       splitting of slips by Udot_c does (results/base/bridge-study.md)
#   make results-segments               each bed segment by segment: force, slider height and
#                                       tilt, creep floor, event rate, the slider's heap
#                                       (results/base/segment-drift.md)
#   make results-heap-split             bed 1 before/after its heap grew, beside bed 2
#                                       (results/base/heap-split.md)
#   make results-block-null             part-2's tests against shuffles that keep the rate
#                                       (results/base/block-null.md)
#   make results-bridges-sample, results-block-null-sample   the same two on part-3
#                                       (results/base/{bridge-study,block-null}-sample.md)
#   make results-studies                all of the studies above (not the Omori look)
#   make results-split-slips            the power inside part-3's gaps after large slips
#                                       (results/base/split-slips.md; pipelines/split_slips.py)
#   make results-omori-confirm          the Omori excess's one confirmatory look, on the data run
#                                       after part-2 once they span 2 800 s (pipelines/omori_confirm.py)
#   make results-omori-replicate        the second look, fixed on 2026-12-25: the same test on the data
#                                       run after part-3 once they span 2 800 s (results/base/omori-replication.md)
#   make results-ratio-confirm          the ratio test's one confirmatory look, fixed on 2026-12-25: the
#                                       data run after part-6 once they span 5 600 s (pipelines/ratio_confirm.py)
# Replica 1 is loaded the paper's way, replica 2 fast (scripts/results-run.sh).
# Without RESULTS_SEGMENTS each replica goes RESULTS_MORE segments past its last committed one
# (results/base/rN/seg-NNN.catalog.h5): a plain `make results-run` always continues the runs,
# by about 3.5 hours of one core each at the default.
RESULTS_MORE ?= 10
results_last_segment = $(lastword $(sort 000 $(patsubst results/base/r$(1)/seg-%.catalog.h5,%,$(wildcard results/base/r$(1)/seg-*.catalog.h5))))
results_segments = $(or $(RESULTS_SEGMENTS),$(shell expr $(call results_last_segment,$(1)) + $(RESULTS_MORE)))

.PHONY: results-run results-run-1 results-run-2 results-collect results-fast
results-run: results-run-1 results-run-2
results-run-1: $(TOOLS)
	scripts/results-run.sh 1 $(call results_segments,1) standard
results-run-2: $(TOOLS)
	scripts/results-run.sh 2 $(call results_segments,2) fast
results-collect: $(TOOLS)
	scripts/results-collect.sh
.PHONY: results-thresholds results-threshold-grid results-bridges results-bridges-sample results-block-null-sample results-segments results-heap-split results-block-null results-split-slips results-omori-confirm results-omori-replicate results-ratio-confirm results-studies
# Every study of results/base/*.md that reads this machine's series, after a collect (the
# Omori confirmation apart: its one look is taken by hand, make results-omori-confirm).
results-studies: results-thresholds results-threshold-grid results-bridges results-split-slips results-segments \
  results-heap-split results-block-null results-bridges-sample results-block-null-sample
# The part the threshold studies and the split-slip count read: part-3 is the Omori
# confirmation's sample (r1 26-41, r2 25-36, run after part-2; frozen after its one look).
RESULTS_STUDY_PART ?= part-3
results-thresholds: $(TOOLS)
	python3 pipelines/threshold_study.py --bin $(BIN) --part $(RESULTS_STUDY_PART)
RESULTS_THRESHOLD_GRID ?= 3e-5,4e-5,5e-5,6e-5,7e-5,8.5e-5,catalog,1.2e-4,1.4e-4,1.7e-4,2e-4,2.5e-4,3e-4,4e-4
results-threshold-grid: $(TOOLS)
	python3 pipelines/threshold_study.py --bin $(BIN) --part $(RESULTS_STUDY_PART) --thresholds $(RESULTS_THRESHOLD_GRID) \
	  --shuffles 20 --out results/base/threshold-grid.md
# Each of the two studies below on a part ($(1)), written to results/base/$(2).md: on part-2
# (looked-at data) and, after its look, on the Omori confirmation's sample (descriptive).
RESULTS_BRIDGES ?= 0,2e-5,3e-5,5e-5,7e-5
bridge_study = python3 pipelines/threshold_study.py --bin $(BIN) --part $(1) --thresholds catalog \
  --bridges $(RESULTS_BRIDGES) --out results/base/$(2).md
results-bridges: $(TOOLS)
	$(call bridge_study,part-2,bridge-study)
results-bridges-sample: $(TOOLS)
	$(call bridge_study,$(RESULTS_STUDY_PART),bridge-study-sample)
results-segments: $(TOOLS) docs/results/bow-wave.png
	python3 pipelines/segment_drift.py --bin $(BIN)
	@mkdir -p build/results/segment-drift
	gnuplot -e "out='build/results/segment-drift/segment-drift'; table='results/base/segment-drift.txt'" figures/segment-drift.gp
	cp build/results/segment-drift/segment-drift.png docs/results/segment-drift.png
# Each bed's slider and its heap at the latest committed state (docs/scene.md "The bow wave").
docs/results/bow-wave.png: results/base/r1/latest.state.h5 results/base/r2/latest.state.h5 figures/bow-wave.gp figures/common.gp $(BIN)/gs-export $(BIN)/gs-bow-wave
	@mkdir -p build/results/bow-wave $(@D)
	for r in 1 2; do $(BIN)/gs-export state -q -i results/base/r$$r/latest.state.h5 -o build/results/bow-wave/r$$r.txt && \
	  $(BIN)/gs-bow-wave -q -i results/base/r$$r/latest.state.h5 -o build/results/bow-wave/r$$r-heap.txt; done
	gnuplot -e "out='build/results/bow-wave/bow-wave'; dir='build/results/bow-wave'" figures/bow-wave.gp
	cp build/results/bow-wave/bow-wave.png $@
# Bed 1 before and after its force rose (segment 23, where its heap had outgrown the face)
# beside bed 2: does the heap change the statistics or only the levels? (pipelines/heap-split.sh)
HEAP_SPLIT_BEFORE ?= 12 22
HEAP_SPLIT_AFTER ?= 23 33
HEAP_SPLIT_BED2 ?= 11 28
results-heap-split: $(TOOLS)
	HEAP_SPLIT_TITLE="Bed 1 before and after its force rose (its heap outgrew the slider's face) beside bed 2; each stretch one run" \
	  pipelines/heap-split.sh $(BIN) "1 $(HEAP_SPLIT_BEFORE)" "1 $(HEAP_SPLIT_AFTER)" "2 $(HEAP_SPLIT_BED2)" results/base/heap-split.md
# The Omori and productivity tests on part-2 (looked-at data) against shuffles that keep the
# rate on scales above each block (docs/null-models.md, "A rate that drifts").
RESULTS_SHUFFLE_BLOCKS ?= 0,100,200,400,700
block_null = python3 pipelines/threshold_study.py --bin $(BIN) --part $(1) --thresholds catalog --shuffles 1000 \
  --shuffle-blocks $(RESULTS_SHUFFLE_BLOCKS) --out results/base/$(2).md
results-block-null: $(TOOLS)
	$(call block_null,part-2,block-null)
results-block-null-sample: $(TOOLS)
	$(call block_null,$(RESULTS_STUDY_PART),block-null-sample)
results-split-slips: $(TOOLS)
	python3 pipelines/split_slips.py --bin $(BIN) --part $(RESULTS_STUDY_PART)
results-omori-confirm: $(TOOLS)
	python3 pipelines/omori_confirm.py --bin $(BIN)
results-omori-replicate: $(TOOLS)
	python3 pipelines/omori_confirm.py --bin $(BIN) --after 3 --out results/base/omori-replication.md
results-ratio-confirm: $(TOOLS)
	python3 pipelines/ratio_confirm.py --bin $(BIN)

# The fast case (c = 1 m/s, 5 s; configs/paper-fast) from replica 1's relaxed bed.
.PHONY: results-fast
results-fast: runs/results/fast/series.h5
runs/results/fast/series.h5: runs/results/r1/relaxed.h5 configs/paper-fast/shear.toml $(BIN)/gs-shear
	@mkdir -p $(@D)
	OMP_NUM_THREADS=1 $(BIN)/gs-shear --config configs/paper-fast/shear.toml --threads 1 --resume-or-start \
	  -i $< -o $@ --state-out runs/results/fast/final.h5 --progress-every 60
