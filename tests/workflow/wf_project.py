"""Helpers of the workflow tests: a project copy with a small config, run with ``snakemake``.

Imported by ``conftest.py`` (fixtures) and the test modules (a module of its own
name, so that it never clashes with ``tests/conftest.py``).

Every test here runs Snakemake as a user would (a subprocess, in a copy of the
project under pytest's tmp dir), never the shipped study in the checkout.

The small study: tyres MP (conventional, footprint scans), BT (run-flat,
footprint table) and ``NX``, a fifth tyre that is no code's business: a config
block plus three data files derived from DS (forces of the stiffness sweep
x 1.1, DS's cleat records and footprint table); roads ``1`` (the first 700 m of
the measured road, 100 km/h) and ``G`` (a generated ISO 8608 class C profile,
60 and 90 km/h); one sprung mass. Nine simulations, about 35 jobs.

Runs that several tests look at (the reference run, the cluster run, ...) are
session-scoped fixtures, so the suite runs each of them once.
"""

from __future__ import annotations

import copy
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
SNAKEMAKE = Path(sys.executable).parent / "snakemake"

#: the new tyre and road of the extensibility test (issue 6)
NEW_TYRE = "NX"
NEW_ROAD = "G"
#: length of the cut of the measured road [m]: >= runflat.road.required_length
#: (2.6 m wheelbase + 30 m lead-in + 2 x 8 s at 100 km/h = 477 m)
ROAD_CUT_M = 700.0
#: stiffness of the new tyre relative to DS (its force column scaled)
NEW_TYRE_STIFFNESS_FACTOR = 1.1

#: the canonical result tables (the files .ci/checksums hashes, and the fit CSVs)
TABLES = [
    "results/tables/appendix5_520kg.csv",
    "results/tables/appendix5_520kg.md",
    "results/tables/summary.csv",
    "results/tables/summary.md",
    "results/tables/total_stiffness.csv",
    "results/metrics.csv",
    "results/roads/roads.csv",
    "results/fits/stiffness.csv",
    "results/fits/contact_length.csv",
    "results/fits/tandem_parameters.csv",
    "results/fits/tandem_reproduction.csv",
    "results/fits/footprints.csv",
    "results/REPORT.md",
]


def small_config():
    """The small study as a config dict (paths relative to the project copy)."""
    cfg = yaml.safe_load((ROOT / "config.yaml").read_text())
    shipped = cfg["tyres"]
    mp, bt = copy.deepcopy(shipped["MP"]), copy.deepcopy(shipped["BT"])
    bt.pop("footprint_images")
    bt["footprint"] = "data/footprint/BT.csv"        # the other a(F) source
    nx = copy.deepcopy(shipped["DS"])
    nx.pop("footprint_images")
    nx.update(name="Nexus test tyre (DS, stiffness x 1.1)", cleat="data/cleat/NX.csv",
              stiffness="data/stiffness/NX.csv", footprint="data/footprint/NX.csv")
    cfg["tyres"] = {"MP": mp, "BT": bt, NEW_TYRE: nx}
    cfg["roads"] = {
        "1": {"file": "data/road/measured_cut.csv", "scale": 1.0, "speeds_kmh": [100]},
        NEW_ROAD: {"iso8608": {"class": "C", "waviness": 2.0, "length_m": ROAD_CUT_M,
                               "spacing_m": 0.05, "seed": 8608},
                   "speeds_kmh": [60, 90]},
    }
    cfg["grid"] = {"tyres": ["MP", "BT", NEW_TYRE], "roads": ["1", NEW_ROAD],
                   "sprung_masses_kg": [520]}
    return cfg


def _write_data(dest):
    """Copy the measurements the small study uses and write the new tyre's and road's files."""
    import numpy as np
    import pandas as pd

    src = ROOT / "data"
    data = dest / "data"
    for sub in ("cleat", "stiffness", "footprint"):
        (data / sub).mkdir(parents=True, exist_ok=True)
    for t in ("MP", "BT"):
        for sub in ("cleat", "stiffness", "footprint"):
            shutil.copy2(src / sub / f"{t}.csv", data / sub / f"{t}.csv")
    shutil.copytree(src / "footprint_images", data / "footprint_images")
    # the fifth tyre: DS's records, a 10 % stiffer carcass
    shutil.copy2(src / "cleat" / "DS.csv", data / "cleat" / f"{NEW_TYRE}.csv")
    shutil.copy2(src / "footprint" / "DS.csv", data / "footprint" / f"{NEW_TYRE}.csv")
    st = pd.read_csv(src / "stiffness" / "DS.csv")
    st["Fz_N"] = (st["Fz_N"] * NEW_TYRE_STIFFNESS_FACTOR).round(2)
    st.to_csv(data / "stiffness" / f"{NEW_TYRE}.csv", index=False, lineterminator="\n")
    # a 700 m cut of the measured road, written as the file itself is
    road = (data / "road")
    road.mkdir(parents=True, exist_ok=True)
    with open(src / "road" / "measured_road.csv") as fin:
        lines = [fin.readline()]
        for line in fin:
            if float(line.split(",", 1)[0]) > ROAD_CUT_M + 1e-9:
                break
            lines.append(line)
    (road / "measured_cut.csv").write_text("".join(lines))
    assert np.isclose(float(lines[-1].split(",")[0]), ROAD_CUT_M)


class Project:
    """A copy of the workflow (Snakefile, workflow/, scripts/, .ci/) with its own config and data."""

    def __init__(self, path, config=None):
        self.path = Path(path)
        self.path.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / "Snakefile", self.path / "Snakefile")
        for d in ("workflow", "scripts", ".ci"):
            shutil.copytree(ROOT / d, self.path / d,
                            ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
        _write_data(self.path)
        self.config = small_config() if config is None else config
        self.write_config()

    # ------------------------------------------------------------------ config
    def write_config(self, config=None, text=None):
        """Write ``config`` (dict, default self.config) or raw ``text`` as the copy's config.yaml."""
        if text is None:
            text = yaml.safe_dump(self.config if config is None else config, sort_keys=False)
        (self.path / "config.yaml").write_text(text)

    # ------------------------------------------------------------------ runs
    def command(self, *args, cores=2):
        return [str(SNAKEMAKE), "--cores", str(cores), *map(str, args)]

    def run(self, *args, cores=2, timeout=600):
        """Run snakemake in the copy; return the CompletedProcess (text output captured)."""
        return subprocess.run(self.command(*args, cores=cores), cwd=self.path,
                              capture_output=True, text=True, timeout=timeout)

    def start(self, *args, cores=2):
        """Start snakemake in its own process group; output goes to files in the copy."""
        n = len(list(self.path.glob("snakemake-*.out")))
        out = open(self.path / f"snakemake-{n}.out", "w")
        proc = subprocess.Popen(self.command(*args, cores=cores), cwd=self.path, stdout=out,
                                stderr=subprocess.STDOUT, text=True, start_new_session=True)
        proc.log_file = out
        return proc

    # ------------------------------------------------------------------ results
    def file(self, rel):
        return self.path / rel

    def read(self, rel):
        return (self.path / rel).read_bytes()

    def stray_files(self):
        """Temporary or partial files left anywhere under results/ (atomic writers' ``.*.tmp``)."""
        res = self.path / "results"
        if not res.exists():
            return []
        return sorted(str(p.relative_to(self.path)) for p in res.rglob("*")
                      if p.is_file() and (p.name.endswith(".tmp") or p.name.startswith(".")
                                          or ".snakemake_timestamp" in p.name))

    def outputs(self):
        """Every file under results/ except logs and benchmarks (relative paths)."""
        res = self.path / "results"
        if not res.exists():
            return []
        return sorted(str(p.relative_to(self.path)) for p in res.rglob("*")
                      if p.is_file() and p.relative_to(res).parts[0] not in ("logs", "benchmarks"))


def kill_group(proc, sig):
    """Send ``sig`` to the process group of ``proc`` (started by Project.start)."""
    try:
        os.killpg(proc.pid, sig)
    except ProcessLookupError:
        pass


def wait_for(predicate, timeout, proc=None, poll=0.1):
    """Wait until predicate() is true; False on timeout or if ``proc`` ended first."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        if proc is not None and proc.poll() is not None:
            return bool(predicate())
        time.sleep(poll)
    return False


def assert_ok(run):
    assert run.returncode == 0, f"snakemake failed:\n{run.stdout[-4000:]}\n{run.stderr[-6000:]}"


__all__ = ["ROOT", "SNAKEMAKE", "NEW_TYRE", "NEW_ROAD", "TABLES", "Project", "kill_group",
           "wait_for", "assert_ok", "signal", "small_config"]
