"""results/REPORT.md: the study's findings, generated from the metrics (no hand-typed numbers)."""
from _helpers import setup

log = setup(snakemake)

import pandas as pd  # noqa: E402

from runflat import io  # noqa: E402
from runflat.tables import conditions_from_roads, report_markdown  # noqa: E402

p = snakemake.params
metrics = pd.read_parquet(snakemake.input.metrics)
stiffness = pd.read_csv(snakemake.input.stiffness, dtype={"axle": str})
text = report_markdown(
    metrics, p.tyres, dict(p.run_flat), conditions_from_roads(p.roads, p.speeds_kmh), p.masses,
    float(p.liftoff_warning_fraction), stiffness=stiffness, tyre_names=dict(p.tyre_names),
    files=dict(p.files),
)
io.write_text(text, snakemake.output[0])
log.info("REPORT.md written (%d lines)", text.count("\n"))
