"""The Appendix-5 tables of every sprung mass and the summary table, as CSV and Markdown."""
from _helpers import setup

log = setup(snakemake)

import pandas as pd  # noqa: E402

from runflat import io  # noqa: E402
from runflat import tables as tb  # noqa: E402

p = snakemake.params
metrics = pd.read_parquet(snakemake.input.metrics)
conditions = tb.conditions_from_roads(p.roads, p.speeds_kmh)
run_flat = dict(p.run_flat)
blocks = {}
for mass, csv_path, md_path in zip(p.masses, snakemake.output.appendix_csv,
                                   snakemake.output.appendix_md):
    b = tb.appendix5(metrics, mass, p.tyres, run_flat, conditions)
    blocks[float(mass)] = b
    io.write_csv(tb.appendix5_csv(b, mass), csv_path)
    io.write_text(tb.appendix5_markdown(b, mass, p.tyres, run_flat), md_path)
summ = tb.summary(blocks)
io.write_csv(tb.summary_csv(summ), snakemake.output.summary_csv)
io.write_text(tb.summary_markdown(summ), snakemake.output.summary_md)
for r in summ.itertuples():
    log.info("%s at %g kg: RFT vs conv. %+.2f %%", r.quantity, r.sprung_mass_kg, r.difference_pct)
