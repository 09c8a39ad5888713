"""One page of body-acceleration PSDs per tyre and sprung mass (MODEL.md section 7)."""
from _helpers import setup

log = setup(snakemake)

import pandas as pd  # noqa: E402

from runflat.plots.results import psd_pages  # noqa: E402
from runflat.tables import conditions_from_roads  # noqa: E402

p = snakemake.params
psd = pd.read_parquet(snakemake.input.psd)
groups = {(str(t), float(m)): g for (t, m), g in psd.groupby(["tyre", "sprung_mass_kg"])}
pages = []
for (tyre, mass), path in zip(p.pages, snakemake.output):
    g = groups.get((str(tyre), float(mass)))
    if g is None:
        raise ValueError(f"{snakemake.input.psd}: no PSD rows for tyre {tyre} at {mass} kg")
    kind = "run-flat" if p.run_flat[tyre] else "conventional"
    pages.append((g, f"{tyre} ({kind}), sprung mass {mass} kg: body acceleration PSD", path))
psd_pages(pages, conditions_from_roads(p.roads, p.speeds_kmh), p.psd_band_Hz)
log.info("%d PSD pages written", len(pages))
