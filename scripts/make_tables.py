"""The result tables: Appendix 5 per sprung mass, the summary (Table 4.4), total stiffness.

CSV files are canonical (fixed columns and row order, values rounded to the
report's precision as strings, see ``runflat.tables``); Markdown files render
the same numbers.
"""
if "snakemake" not in globals():  # run by hand (debugging): this job's snakemake object
    from _helpers import mock_snakemake

    snakemake = mock_snakemake("result_tables")

from _helpers import read_frame, setup  # noqa: E402

log = setup(snakemake)


from runflat import io  # noqa: E402
from runflat import tables as tb  # noqa: E402
from runflat.tyre import load_tyre  # noqa: E402

p, out = snakemake.params, snakemake.output
metrics = read_frame(snakemake.input.metrics)
conditions = tb.conditions_from_roads(p.roads, p.speeds_kmh)
run_flat = dict(p.run_flat)
blocks = {}
for mass, csv_path, md_path in zip(p.masses, out.appendix_csv, out.appendix_md):
    b = tb.appendix5(metrics, mass, p.tyres, run_flat, conditions)
    blocks[float(mass)] = b
    io.write_csv(tb.appendix5_csv(b, mass), csv_path)
    io.write_text(tb.appendix5_markdown(b, mass, p.tyres, run_flat), md_path)
summ = tb.summary(blocks)
io.write_csv(tb.summary_csv(summ), out.summary_csv)
io.write_text(tb.summary_markdown(summ), out.summary_md)
for r in summ.itertuples():
    log.info("%s at %g kg: RFT vs conv. %+.2f %%", r.quantity, r.sprung_mass_kg, r.difference_pct)

stiffness = tb.total_stiffness_table([load_tyre(f) for f in snakemake.input.tyres],
                                     dict(p.suspension_N_per_m), p.load_range_N, p.n_points)
io.write_csv(tb.total_stiffness_csv(stiffness), out.stiffness)
