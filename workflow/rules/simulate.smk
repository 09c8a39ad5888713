# Stage 3: the half-vehicle simulations (MODEL.md sections 1-4), one job per grid point
# (tyre x road x speed x sprung mass; 64 for the shipped config), so `snakemake -j2` runs two
# at a time and a cluster executor can spread them. The run files feed the analysis stage only
# and are temporary unless `simulation.keep_series` is true; they are not final targets.
# what the integration depends on (keep_series only decides whether the output is temporary)
SIMULATION = {k: v for k, v in config["simulation"].items() if k != "keep_series"}


rule simulate:
    """Time series of one grid point: RK4 half-vehicle over the tyre's basic curve of the road."""
    input:
        tyre="results/tyres/{tyre}.json",
        basic_curve="results/basic_curves/{tyre}_road{road}.parquet",
    output:
        run_output("results/runs/{mass}kg/{tyre}_road{road}_{speed}kmh.parquet"),
    params:
        vehicle=config["vehicle"],
        simulation=SIMULATION,
        mass_kg=lambda w: float(w.mass),
        speed_kmh=lambda w: float(w.speed),
        tyre=lambda w: w.tyre,
        road=lambda w: w.road,
    log:
        "results/logs/simulate/{mass}kg_{tyre}_road{road}_{speed}kmh.log",
    benchmark:
        "results/benchmarks/simulate/{mass}kg_{tyre}_road{road}_{speed}kmh.tsv"
    conda:
        "../envs/runflat.yaml"
    script:
        "../../scripts/simulate.py"
