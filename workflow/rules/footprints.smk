# Issue 9: half contact lengths from inked footprint scans (MODEL.md section 4).
# Included by the Snakefile after common.smk; `fit_contact_length` (identify.smk)
# reads results/fits/footprints/{tyre}.csv when the tyre names `footprint_images`.


def footprint_image_inputs(wildcards):
    """The tyre's footprint index and, read from it, the tyre's image files."""
    t = config["tyres"][wildcards.tyre]
    if "footprint_images" not in t:
        raise ValueError(f"config key tyres.{wildcards.tyre}: names no 'footprint_images' index, "
                         "so there are no footprint scans to fit")
    index = t["footprint_images"]
    images = []
    try:
        from runflat.io import InputError, read_footprint_index

        idx = read_footprint_index(index)
        images = sorted(idx.loc[idx["tyre"] == wildcards.tyre, "file"])
    except (InputError, OSError):
        # missing or malformed index: let the job run and report it, file and field named
        pass
    return {"index": index, "images": images}


rule fit_footprints:
    """Super-ellipse fits of one tyre's footprint scans: a_c, b_c, c per load."""
    input:
        unpack(footprint_image_inputs),
    output:
        table="results/fits/footprints/{tyre}.csv",
        figure="results/figures/identification/footprints_{tyre}.png",
    log:
        "results/logs/fit_footprints/{tyre}.log",
    benchmark:
        "results/benchmarks/fit_footprints/{tyre}.tsv"
    script:
        "../../scripts/fit_footprints.py"


FINAL += [f"results/figures/identification/footprints_{t}.png"
          for t in config["tyres"] if "footprint_images" in config["tyres"][t]]
