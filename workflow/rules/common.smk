# Helpers shared by all rules: config validation, the simulation grid, file names.
import math

import pandas as pd
from snakemake.utils import validate


def _normalise(cfg):
    """YAML reads `1:` as an int key; road names are strings everywhere."""
    if isinstance(cfg.get("roads"), dict):
        cfg["roads"] = {str(k): v for k, v in cfg["roads"].items()}
    grid = cfg.get("grid")
    if isinstance(grid, dict) and isinstance(grid.get("roads"), list):
        grid["roads"] = [str(r) for r in grid["roads"]]
    return cfg


class ConfigError(Exception):
    pass


def _check_config(cfg):
    """Cross-checks the JSON schema cannot express; each names the key."""
    tyres = cfg["tyres"]
    roads = cfg["roads"]
    for t in cfg["grid"]["tyres"]:
        if t not in tyres:
            raise ConfigError(f"config key grid.tyres: tyre '{t}' is not defined under 'tyres' "
                              f"(defined: {sorted(tyres)})")
    for r in cfg["grid"]["roads"]:
        if r not in roads:
            raise ConfigError(f"config key grid.roads: road '{r}' is not defined under 'roads' "
                              f"(defined: {sorted(roads)})")
    lo, hi = cfg["analysis"]["comfort_band_Hz"]
    if not 0 < lo < hi:
        raise ConfigError("config key analysis.comfort_band_Hz: needs 0 < low < high")
    for key, rng in (("road_analysis.band_cycles_per_m", cfg["road_analysis"]["band_cycles_per_m"]),
                     ("analysis.psd_plot_band_Hz", cfg["analysis"]["psd_plot_band_Hz"])):
        if not 0 < rng[0] < rng[1]:
            raise ConfigError(f"config key {key}: needs 0 < low < high")
    for p, (blo, bhi) in cfg["identification"]["bounds"].items():
        x0 = cfg["identification"]["initial"][p]
        if not blo < bhi:
            raise ConfigError(f"config key identification.bounds.{p}: lower bound must be below upper")
        if not blo <= x0 <= bhi:
            raise ConfigError(f"config key identification.initial.{p}: {x0} outside bounds [{blo}, {bhi}]")
    sim = cfg["simulation"]
    if sim["time_step_s"] > 1.0 / sim["sample_rate_Hz"]:
        raise ConfigError("config key simulation.time_step_s: must not exceed 1/sample_rate_Hz")


_normalise(config)
validate(config, "../schemas/config.schema.yaml")
_check_config(config)

TYRES = list(config["grid"]["tyres"])
ROADS = list(config["grid"]["roads"])
MASSES = [int(m) if float(m).is_integer() else m for m in config["grid"]["sprung_masses_kg"]]


def fmt_num(v):
    """Number as it appears in file names: 100.0 -> '100', 12.5 -> '12.5'."""
    v = float(v)
    return str(int(v)) if v.is_integer() else f"{v:g}"


def grid_table():
    """The simulation grid as a frame: one row per (tyre, road, speed, mass)."""
    rows = []
    for mass in MASSES:
        for road in ROADS:
            for speed in config["roads"][road]["speeds_kmh"]:
                for tyre in TYRES:
                    rows.append(dict(tyre=tyre, road=road, speed=fmt_num(speed),
                                     mass=fmt_num(mass)))
    return pd.DataFrame(rows, columns=["tyre", "road", "speed", "mass"])


GRID = grid_table()

# Final targets: every rules file appends what `rule all` must produce.
FINAL = []


def run_files(kind="runs"):
    """Per-grid-point output files, in grid order."""
    return [f"results/{kind}/{r.mass}kg/{r.tyre}_road{r.road}_{r.speed}kmh.parquet"
            for r in GRID.itertuples()]


def tyre_cfg(wildcards):
    return config["tyres"][wildcards.tyre]


def road_cfg(wildcards):
    return config["roads"][wildcards.road]


def tyre_inputs(kind):
    """Input function: the data file of kind `kind` named by the tyre's config block."""
    def f(wildcards):
        return config["tyres"][wildcards.tyre][kind]
    return f


def footprint_input(wildcards):
    t = config["tyres"][wildcards.tyre]
    if "footprint_images" in t:
        return f"results/fits/footprints/{wildcards.tyre}.csv"
    return t["footprint"]


wildcard_constraints:
    tyre="[A-Za-z][A-Za-z0-9]*",
    road="[A-Za-z0-9]+",
    speed="[0-9.]+",
    mass="[0-9.]+",
