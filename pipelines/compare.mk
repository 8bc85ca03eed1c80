# make compare-lammps (issue 13): the scaled scene with each disk slider, 3 seeds, slow and
# fast, in LAMMPS and in granseis (like for like, and our stable recipe), side by side in
# docs/compare-lammps-tables.md; docs/compare-lammps.md, written by hand, reads them.
# Optional: installs lammps; not part of make test. About 1.3 CPU-hours with the defaults (40 min
# on the 2-core machine, 2026-12-25)
# (COMPARE_FLAGS="--seeds 1 --slow 30" for a first look in ~15 min).
COMPARE_FLAGS ?=

.PHONY: compare-lammps
compare-lammps: $(TOOLS)
	@GRANSEIS_WITH_LAMMPS=1 scripts/deps.sh
	python3 pipelines/compare/compare_lammps.py --out docs/compare-lammps-tables $(COMPARE_FLAGS)
