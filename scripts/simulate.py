"""Simulate one grid point: the half-vehicle with one tyre over one basic curve at one speed."""
if "snakemake" not in globals():  # run by hand (debugging): this job's snakemake object
    from _helpers import mock_snakemake

    snakemake = mock_snakemake("simulate", tyre="MP", road="1", speed="100", mass="520")

from _helpers import read_columns, setup  # noqa: E402

log = setup(snakemake)

import sys  # noqa: E402
import time  # noqa: E402

# Start-up matters: this runs once per grid point. The kernel needs no BLAS, but numba
# imports scipy's (0.3 s) on first use unless told it is absent. No pandas either: the
# basic curve is read and the run written through pyarrow buffers (pandas costs 0.4 s).
sys.modules.setdefault("scipy.linalg.cython_blas", None)

import numpy as np  # noqa: E402
import pyarrow.parquet as pq  # noqa: E402

from runflat import simulate  # noqa: E402
from runflat.io import atomic_path  # noqa: E402
from runflat.tyre import load_tyre  # noqa: E402
from runflat.vehicle import HalfCar  # noqa: E402

p = snakemake.params
label = f"grid point tyre={p.tyre} road={p.road} speed={p.speed_kmh:g} km/h mass={p.mass_kg:g} kg"
sim = p.simulation

tyre = load_tyre(snakemake.input.tyre)
curve = read_columns(snakemake.input.basic_curve, ["x_m", "basic_m"])
x = curve["x_m"].astype(np.float64)
B = curve["basic_m"].astype(np.float64)

car = HalfCar.for_tyre(dict(p.vehicle), p.mass_kg, tyre)
t0 = time.perf_counter()
setup_ = simulate.prepare(car, tyre, x, B, p.speed_kmh, time_step_s=sim["time_step_s"],
                          sample_rate_Hz=sim["sample_rate_Hz"], lead_in_m=sim["lead_in_m"],
                          label=label)
series = simulate.integrate(setup_)
elapsed = time.perf_counter() - t0
meta = simulate.metadata(setup_, tyre=p.tyre, road=p.road, speed_kmh=p.speed_kmh,
                         sprung_mass_kg=p.mass_kg)
with atomic_path(snakemake.output[0]) as tmp:
    # no dictionary encoding: ~40k distinct floats per column never fit one, and trying costs
    # 50 ms a job (the table read back is the same; the file is a third smaller)
    pq.write_table(simulate.to_table(series, meta), tmp, use_dictionary=False)

log.info("%s: %d steps, %d samples (%.1f m after a %.0f m lead-in) in %.2f s; RMS acc_cog %.3f "
         "m/s^2, RMS dyn. load front/rear %.0f/%.0f N; lift-off front/rear %.2f/%.2f %%",
         label, setup_.n_steps, setup_.n_samples,
         series["x_front_m"][-1] - series["x_front_m"][0], setup_.lead_in_m, elapsed,
         np.sqrt(np.mean(series["acc_cog"] ** 2)),
         np.sqrt(np.mean(series["dyn_load_front_N"] ** 2)),
         np.sqrt(np.mean(series["dyn_load_rear_N"] ** 2)),
         100 * series["liftoff_front"].mean(), 100 * series["liftoff_rear"].mean())
