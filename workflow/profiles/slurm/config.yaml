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
# prints this block from results/benchmarks/ of a whole-study run (here the shipped study
# with job_size tyre on the idle 2-core machine, 2026-12-16; basic_curve from an earlier
# grid_point run; comments: jobs, longest wall time, largest script RSS).
# Memory = 1.5 x (script RSS + 370 MB for the job's two Snakemake processes and srun),
# rounded up to 100 MB, at least 800 MB (a job of under a second is not sampled: the RSS
# of 3-6 MB below is Snakemake's first sample); time limit 10 x the longest job, at least
# 5 min (jobs take 0.2-6 s on an idle machine); both doubled on the retry.
set-resources:
  analyse_obstacles:     {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 2.8 s, <= 227 MB
  analyse_roads:         {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.7 s, <= 183 MB
  analyse_runs:          {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.3 s, <= 202 MB
  basic_curve:           {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 16 jobs, <= 2.2 s, <= 101 MB
  compare_published:     {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.8 s, <= 176 MB
  compile_kernel:        {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.7 s, <= 145 MB
  export_tir:            {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 0.2 s, <= 3 MB
  fit_contact_length:    {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 0.7 s, <= 115 MB
  fit_footprints:        {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 1.8 s, <= 204 MB
  fit_stiffness:         {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 0.7 s, <= 117 MB
  fit_tables:            {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.3 s, <= 153 MB
  fit_tandem:            {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 2.1 s, <= 213 MB
  make_report:           {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.7 s, <= 129 MB
  plot_basic_curves:     {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.2 s, <= 119 MB
  plot_footprints:       {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 2.5 s, <= 198 MB
  plot_stiffness:        {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.4 s, <= 153 MB
  plot_tandem:           {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 5.5 s, <= 193 MB
  prepare_road:          {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 9 jobs, <= 0.5 s, <= 143 MB
  published_diagnostics: {mem_mb: "900 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 1.7 s, <= 210 MB
  published_verdicts:    {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.7 s, <= 119 MB
  result_figures:        {mem_mb: "1000 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 5.9 s, <= 235 MB
  result_tables:         {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.8 s, <= 128 MB
  simulate:              {mem_mb: "1100 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 3.5 s, <= 310 MB
  simulate_obstacle:     {mem_mb: "1000 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 1.2 s, <= 270 MB
  tir_table:             {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.6 s, <= 113 MB
  tyre_parameters:       {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 4 jobs, <= 0.3 s, <= 6 MB
  write_road_crg:        {mem_mb: "800 * attempt", runtime: "5 * attempt"}   # 1 jobs, <= 0.3 s, <= 3 MB
