"""Per-rule SLURM limits from what the jobs measurably use (``workflow/profiles/slurm``).

Reads the benchmark files of a finished run, ``results/benchmarks/<rule>/*.tsv``
(Snakemake's ``benchmark:``: wall time ``s`` [s] and peak resident memory ``max_rss``
[MB] of each job's script), and prints the profile's ``set-resources`` block:

- ``mem_mb`` = 1.5 x (largest peak RSS of the rule + the job's own Snakemake processes,
  ``JOB_OVERHEAD_MB``), rounded up to 100 MB, at least ``MIN_MEM_MB``;
- ``runtime`` = 10 x the longest wall time, at least ``MIN_RUNTIME_MIN``, whole minutes;

both times ``attempt``, so the profile's one retry gets twice the limits.

    python benchmarks/slurm_resources.py [results/benchmarks]
"""

import csv
import math
import sys
from pathlib import Path

#: memory of what every SLURM job runs around the rule's script [MB]: two Snakemake
#: processes (the plugin's job-step executor in the batch step and the one inside
#: ``srun`` that runs the rule), 177 MB each, and srun, 8 MB; measured with ps during a
#: run of tests/workflow/test_slurm.py. A cluster that limits memory per job (cgroups)
#: counts them all.
JOB_OVERHEAD_MB = 370
MEM_MARGIN = 1.5
#: the least memory a job is given [MB]: Snakemake samples a job's memory about once a
#: second, so a job of well under a second reports only its first sample (3-6 MB)
MIN_MEM_MB = 800
TIME_MARGIN = 10
MIN_RUNTIME_MIN = 5


def measured(bench_dir):
    """rule -> (jobs, longest wall time [s], largest peak RSS [MB])."""
    out = {}
    for rule_dir in sorted(p for p in Path(bench_dir).iterdir() if p.is_dir()):
        s, rss = [], []
        for f in rule_dir.rglob("*.tsv"):
            with open(f, newline="") as fh:
                for row in csv.DictReader(fh, delimiter="\t"):
                    s.append(float(row["s"]))
                    rss.append(float(row["max_rss"]) if row["max_rss"] != "NA" else 0.0)
        if s:
            out[rule_dir.name] = (len(s), max(s), max(rss))
    return out


def limits(wall_s, rss_mb):
    """(mem_mb, runtime [min]) for a rule whose jobs took ``wall_s`` and ``rss_mb`` at most."""
    mem = max(MIN_MEM_MB, math.ceil(MEM_MARGIN * (rss_mb + JOB_OVERHEAD_MB) / 100) * 100)
    runtime = max(MIN_RUNTIME_MIN, math.ceil(TIME_MARGIN * wall_s / 60))
    return mem, runtime


def main(bench_dir="results/benchmarks"):
    rows = measured(bench_dir)
    if not rows:
        sys.exit(f"{bench_dir}: no benchmark files (run the study first)")
    print("set-resources:")
    width = max(map(len, rows)) + 1
    for rule, (n, wall, rss) in rows.items():
        mem, runtime = limits(wall, rss)
        print(f"  {rule + ':':<{width}} {{mem_mb: \"{mem} * attempt\", "
              f"runtime: \"{runtime} * attempt\"}}   # {n} jobs, <= {wall:.1f} s, "
              f"<= {rss:.0f} MB")


if __name__ == "__main__":
    main(*sys.argv[1:])
