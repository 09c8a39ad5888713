# runflat: run-flat versus conventional tyres, a model-based ride-comfort study.
#   snakemake -j2          the whole study (see README.md)
#   snakemake -n           the DAG, dry run
from snakemake.utils import min_version

min_version("8.20")


configfile: "config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/footprints.smk"
include: "workflow/rules/identify.smk"
include: "workflow/rules/roads.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/studies.smk"  # before analyse.smk: make_report takes the studies' tables
include: "workflow/rules/analyse.smk"


rule all:
    default_target: True
    input:
        FINAL,
