"""Basic curve of one tyre's cam moved over one road (MODEL.md section 3)."""
from _helpers import setup

log = setup(snakemake)

import pandas as pd  # noqa: E402

from runflat import io  # noqa: E402
from runflat.enveloping import basic_curve  # noqa: E402
from runflat.tyre import load_tyre  # noqa: E402

tyre = load_tyre(snakemake.input.tyre)
df = pd.read_parquet(snakemake.input.road)
x, z = df["x_m"].to_numpy(), df["z_m"].to_numpy()
dx = (x[-1] - x[0]) / (x.size - 1)
a_e, b_e, c_e = tyre.cam
B = basic_curve(z, dx, a_e, b_e, c_e)
log.info("%s on road %s: cam a_e = %.4f m, b_e = %.4f m, c_e = %.4f; max(B - z) = %.3g m",
         tyre.code, snakemake.wildcards.road, a_e, b_e, c_e, float((B - z).max()))
io.write_parquet(pd.DataFrame({"x_m": x, "basic_m": B}), snakemake.output[0])
