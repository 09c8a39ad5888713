# A local stand-in for a cluster: the cluster-generic executor submits every job
# through submit.sh, which starts the job script in the background and prints a
# job id, as sbatch or qsub would. Used by tests/workflow/test_cluster.py.
#   snakemake --profile workflow/profiles/local-cluster
executor: cluster-generic
cluster-generic-submit-cmd: "workflow/profiles/local-cluster/submit.sh"
jobs: 2
latency-wait: 5
rerun-incomplete: true
