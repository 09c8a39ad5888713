#!/usr/bin/env bash
# Minimal "scheduler": run the job script detached, record it, print a job id.
set -euo pipefail
jobscript="${@: -1}"
logdir=".snakemake/local-cluster"
mkdir -p "$logdir"
id="local-$(date +%s%N)-$$"
nohup bash "$jobscript" > "$logdir/$id.out" 2> "$logdir/$id.err" < /dev/null &
echo "$id"
