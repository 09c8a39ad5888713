# Snakemake profile for a SLURM cluster (snakemake-executor-plugin-slurm >= 2.8), see
# docs/topics/slurm.md:
#   export RUNFLAT_SLURM_ACCOUNT=my_account RUNFLAT_SLURM_PARTITION=short   # both optional
#   snakemake --profile workflow/profiles/slurm
# Tested for real on a one-node SLURM (.ci/slurm-up, tests/workflow/test_slurm.py).
# One SLURM job per tyre by default; add --config 'simulation={job_size: tyre_road}' (per tyre
# x road) or 'simulation={job_size: grid_point}' (per grid point), docs/topics/job_sizes.md.
__use_yte__: true
__definitions__:
  - import os
executor: slurm
jobs: 100
latency-wait: 60
# a job that fails (e.g. hits its time or memory limit) is submitted once more, with
# the limits that grow with `attempt` below
retries: 1
rerun-incomplete: true
printshellcmds: true
# Status of the submitted jobs: `squeue` works on every cluster, with or without
# accounting (slurmdbd); set RUNFLAT_SLURM_STATUS_COMMAND=sacct where accounting
# keeps finished jobs longer than MinJobAge (default 300 s).
slurm-status-command: ?os.environ.get("RUNFLAT_SLURM_STATUS_COMMAND", "squeue")
# Polling: the first query 10 s after the first submission; after that the plugin waits
# slurm-init-seconds-before-status-checks (here 10 s) after a query that saw a job
# finish, and 10 s longer after each query that saw none (at most 180 s).
seconds-between-status-checks: 10
slurm-init-seconds-before-status-checks: 10
# Account and partition come from the environment, so no tracked file is edited per
# site; unset, the plugin lets SLURM choose (the user's default account, the default
# partition). A site profile of one's own can also set them: see docs/topics/slurm.md.
default-resources:
  ?if os.environ.get("RUNFLAT_SLURM_ACCOUNT"):
    slurm_account: ?os.environ["RUNFLAT_SLURM_ACCOUNT"]
  ?if os.environ.get("RUNFLAT_SLURM_PARTITION"):
    slurm_partition: ?os.environ["RUNFLAT_SLURM_PARTITION"]
  # any rule not listed under set-resources (new rules, the optional studies)
  runtime: "30 * attempt"       # [min]
  mem_mb: "2000 * attempt"
  cpus_per_task: 1
# Per rule, from what the jobs measurably use: `python benchmarks/slurm_resources.py`
# prints this block from results/benchmarks/ of a whole-study run (here on the 2-core
# machine under heavy load; comments: jobs, longest wall time, largest script RSS).
# Memory = 1.5 x (script RSS + 370 MB for the job's two Snakemake processes and srun),
# rounded up to 100 MB; time limit 10 x the longest job, at least 5 min (jobs take
# 1-6 s on an idle machine); both doubled on the retry.
set-resources:
  analyse_roads:      {mem_mb: "1000 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 17.3 s, <= 248 MB
  analyse_runs:       {mem_mb: "1200 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 6.9 s, <= 378 MB
  basic_curve:        {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 16 jobs, <= 2.2 s, <= 101 MB
  fit_contact_length: {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 4.4 s, <= 116 MB
  fit_footprints:     {mem_mb: "1000 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 19.3 s, <= 267 MB
  fit_stiffness:      {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 8.8 s, <= 152 MB
  fit_tables:         {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 3.9 s, <= 160 MB
  fit_tandem:         {mem_mb: "1000 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 18.4 s, <= 239 MB
  make_report:        {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.4 s, <= 127 MB
  plot_basic_curves:  {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 5.4 s, <= 125 MB
  prepare_road:       {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 5.1 s, <= 144 MB
  result_figures:     {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 11.7 s, <= 221 MB
  result_tables:      {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 3.0 s, <= 128 MB
  simulate:           {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 64 jobs, <= 20.0 s, <= 222 MB
  tyre_parameters:    {mem_mb: "700 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 1.6 s, <= 37 MB
