"""Figure: one road and the basic curves of all grid tyres over a short stretch."""
from _helpers import setup

log = setup(snakemake)

import pandas as pd  # noqa: E402

from runflat.plots import roads as plots  # noqa: E402

p = snakemake.params
df = pd.read_parquet(snakemake.input.road)
x, z = df["x_m"].to_numpy(), df["z_m"].to_numpy()
curves = {}
for tyre, path in zip(p.tyres, snakemake.input.curves):
    b = pd.read_parquet(path)
    if len(b) != len(df):
        raise ValueError(f"{path}: {len(b)} rows, road {p.road} has {len(df)}")
    curves[tyre] = b["basic_m"].to_numpy()
lo, hi = plots.feature_window(x, z, curves, p.window_m)
log.info("road %s: stretch %.2f-%.2f m", p.road, lo, hi)
plots.basic_curves(x, z, curves, p.road, snakemake.output[0], window_m=p.window_m)
