# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm, pinned in
# requirements.lock). Run from the repository root:
#   snakemake --profile profiles/slurm --configfile config/paper.yaml \
#       --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
# (or edit default-resources below). Rerunning the same command resumes: finished files are
# kept, incomplete ones are remade.
executor: slurm
jobs: 200                      # jobs queued or running at once
latency-wait: 60               # shared file systems show new files late
retries: 1                     # one resubmission after a node failure or a time-out
rerun-incomplete: true
keep-going: true               # one failed run does not stop the sweep
printshellcmds: true
# rechecks of the queue every 10 s, not every second: at Snakemake's default (100/1s) each
# finished job starts one more chain of rechecks (see the Makefile)
max-jobs-per-timespan: "1000/10s"
# Per-job requests: the simulation rules size theirs from jns.plan (mem_mb: the measured peaks
# of the default study scaled with size; runtime: three times the estimate, at least
# 10 minutes; see workflow/rules/common.smk). Everything else is small (under 300 MB and
# 15 s measured on the default study).
default-resources:
  slurm_account: "none"        # set yours: a controller without accounting accepts "none"
  # slurm_partition: NAME     # absent: the cluster's default partition
  mem_mb: 1000
  runtime: 15
set-threads:
  packing: 1
