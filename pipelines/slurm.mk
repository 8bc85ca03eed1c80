# make test-slurm (issue 17): the pipelines under a real Slurm, a one-node cluster on this
# machine (scripts/slurm-local.sh, root; installs slurm-wlm and munge if missing).
#   1. the ci pipeline inside an allocation, simulations as job steps
#      (make LAUNCH='srun -n1 -c1' -j2 ci-pipeline), has the same bits as without Slurm;
#   2. pre-emption: gs-shear as a job step gets `scancel --signal=TERM`, exits 5 with a
#      checkpoint, and the re-run stage resumes to the same bits as an uninterrupted run;
#   3. pipelines/slurm/granseis.sbatch: the batch shell gets the time-limit signal, the job
#      checkpoints, requeues itself and finishes the target, same bits again, a log per stage.
# pipelines/slurm/check-slurm.sh does the work, in build/test-slurm.XXXXXX (removed when it
# passes, kept when it fails). It leaves the cluster up (scripts/slurm-local.sh down stops it).
# Not part of make test (it needs root and starts daemons); .ci/run runs it as its own step.

# The pre-emption study: the ci bed (configs/ci) with a longer pull that checkpoints often
# (configs/slurm-preempt/shear.toml); only its replica's stages, no analysis.
slurm-preempt.dir := configs/slurm-preempt
slurm-preempt.base := ci-sim
slurm-preempt.R := 1
ifdef DEM_REPLICA
$(eval $(call DEM_REPLICA,slurm-preempt,1))
else
$(error pipelines/slurm.mk: include it after pipelines/granseis.mk (DEM_REPLICA is not defined))
endif

# The make it runs, named through another variable: a recipe that names $(MAKE) runs even
# under make -n, and this one starts daemons and jobs.
SLURM_CHECK_MAKE = $(MAKE) --no-print-directory
.PHONY: test-slurm
test-slurm: $(TOOLS)
	pipelines/slurm/check-slurm.sh "$(SLURM_CHECK_MAKE)" $(BIN)
