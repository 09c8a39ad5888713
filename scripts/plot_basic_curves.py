"""Figure: one road and the basic curves of all grid tyres over a short stretch."""
if "snakemake" not in globals():  # run by hand (debugging): this job's snakemake object
    from _helpers import mock_snakemake

    snakemake = mock_snakemake("plot_basic_curves")

from _helpers import read_columns, setup  # noqa: E402

log = setup(snakemake)

from runflat.plots import roads as plots  # noqa: E402

p = snakemake.params
road = read_columns(snakemake.input.road, ["x_m", "z_m"])  # pyarrow only: no pandas start-up
x, z = road["x_m"], road["z_m"]
curves = {}
for tyre, path in zip(p.tyres, snakemake.input.curves):
    b = read_columns(path, ["basic_m"])["basic_m"]
    if len(b) != len(x):
        raise ValueError(f"{path}: {len(b)} rows, road {p.road} has {len(x)}")
    curves[tyre] = b
lo, hi = plots.feature_window(x, z, curves, p.window_m)
log.info("road %s: stretch %.2f-%.2f m", p.road, lo, hi)
plots.basic_curves(x, z, curves, p.road, snakemake.output[0], window_m=p.window_m)
