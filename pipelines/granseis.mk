# granseis pipelines: every study of the paper as Make stages, and one target per figure.
#
#   make demo            the demo study end to end: figures + exponents beside the paper's
#   make ci-pipeline     the ci study end to end (seconds)
#   make paper           every figure of the paper at full size (days of CPU: see README)
#   make fig-NAME        one paper figure and exactly the stages it needs (make fig-list)
#   make study-NAME      one study up to its statistics tables (make study-list)
#   make results         docs/results.md and its figures from results/ (no simulation; mk/results.mk)
#   make LAUNCH='srun -n1 -c2' THREADS=2 -j64 paper     simulations as Slurm job steps
#
# Layout (README, "Pipelines and figures"):
#   runs/<study>/r<k>/{packed,relaxed,series,final}.h5   replica k = 1..R (seed = k)
#   runs/<study>/{catalog,shuffles,stats}.h5, runs/<study>/tables/*.txt
#   runs/<figset>/figures/<name>.{png,pdf}
#
# The fragments are included in this order (studies are registered before rules are made).
include pipelines/mk/config.mk
include pipelines/mk/studies.mk
include pipelines/mk/stages.mk
include pipelines/mk/figures.mk
include pipelines/mk/targets.mk
include pipelines/mk/results.mk
