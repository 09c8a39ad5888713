"""The ISO 2631-1 weighting W_k over frequency (MODEL.md section 7)."""
from _helpers import setup

log = setup(snakemake)

import numpy as np  # noqa: E402

from runflat.comfort import wk_weighting  # noqa: E402
from runflat.plots.results import wk_weighting as plot_wk  # noqa: E402

f = np.logspace(np.log10(snakemake.params.range_Hz[0]), np.log10(snakemake.params.range_Hz[1]), 600)
plot_wk(f, wk_weighting(f), snakemake.params.comfort_band_Hz, snakemake.output[0])
log.info("W_k figure written")
