"""Total vertical stiffness of suspension and tyre in series, table and figure (MODEL.md 7)."""
from _helpers import setup

log = setup(snakemake)

from runflat import io  # noqa: E402
from runflat.plots.results import total_stiffness  # noqa: E402
from runflat.tables import total_stiffness_csv, total_stiffness_table  # noqa: E402
from runflat.tyre import load_tyre  # noqa: E402

p = snakemake.params
tyres = [load_tyre(path) for path in snakemake.input.tyres]
table = total_stiffness_table(tyres, dict(p.suspension_N_per_m), p.load_range_N, p.n_points)
io.write_csv(total_stiffness_csv(table), snakemake.output.table)
total_stiffness(table, {t.code: t.run_flat for t in tyres}, snakemake.output.figure)
for axle, g in table.groupby("axle", sort=False):
    log.info("%s: RFT vs conv. total stiffness %+.3f .. %+.3f %%", axle,
             g["difference_pct"].min(), g["difference_pct"].max())
