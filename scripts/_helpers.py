"""Shared plumbing of the Snakemake entry points (no physics here).

``setup(snakemake)`` sends log records to the rule's log file and to stderr,
and turns an uncaught exception into one clear ``ERROR:`` line (bad input) or
a logged traceback (a bug), exiting non-zero either way.
"""

import logging
import sys
from pathlib import Path

try:  # installed (README) or, e.g. in a --use-conda environment, from the checkout
    import runflat  # noqa: F401
except ImportError:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))


def setup(snakemake):
    """Configure logging for a script run by Snakemake; return the logger."""
    handlers = [logging.StreamHandler(sys.stderr)]
    if snakemake.log:
        handlers.append(logging.FileHandler(snakemake.log[0], mode="w"))
    logging.basicConfig(level=logging.INFO, handlers=handlers, force=True,
                        format=f"[{snakemake.rule}] %(levelname)s: %(message)s")
    log = logging.getLogger(snakemake.rule)
    wc = dict(snakemake.wildcards.items()) if snakemake.wildcards else {}

    def hook(kind, value, tb):
        from runflat.io import InputError

        where = ", ".join(f"{k}={v}" for k, v in wc.items())
        prefix = f"rule {snakemake.rule}" + (f" ({where})" if where else "")
        if isinstance(value, (InputError, ValueError)):
            log.error("%s: %s", prefix, value)
        else:
            log.error("%s failed", prefix, exc_info=(kind, value, tb))
        sys.exit(1)

    sys.excepthook = hook
    return log
