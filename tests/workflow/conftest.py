"""Fixtures of the workflow tests (helpers in ``wf_project.py``).

``project``: a fresh, not yet run copy of the project with the small config.
``reference_run``: the small study run once, uninterrupted, locally (session-scoped, one
run shared by all xdist workers): the reference the reproducibility, cluster, SLURM and
kill-and-resume tests compare with, and the finished study the edit tests clone.
Every test in this directory carries the ``workflow`` marker.
"""

import json
import subprocess
from pathlib import Path

import pytest
from filelock import FileLock
from wf_project import Project, assert_ok

HERE = Path(__file__).resolve().parent


#: the files that start the run, in this order (with ``--dist loadfile
#: --no-loadscope-reorder``, pyproject.toml, each xdist worker takes the next file): the
#: SLURM run waits mostly on SLURM's status polling, so it goes first, beside the others
FIRST = ("test_slurm.py", "test_mock.py", "test_bad_input.py")


def pytest_collection_modifyitems(items):
    for item in items:
        if Path(str(item.fspath)).resolve().parent == HERE:
            item.add_marker(pytest.mark.workflow)

    def rank(item):
        path = Path(str(item.fspath)).resolve()
        if path.parent != HERE:
            return len(FIRST) + 1               # unit tests last: short, they fill the gaps
        return FIRST.index(path.name) if path.name in FIRST else len(FIRST)

    items.sort(key=rank)                        # stable: the order within a file is kept


@pytest.fixture
def project(tmp_path):
    """A fresh copy of the project with the small config (not run)."""
    return Project(tmp_path / "proj")


@pytest.fixture(scope="session")
def reference_run(tmp_path_factory, worker_id):
    """The small study, run once uninterrupted with ``snakemake --cores 2``.

    Under pytest-xdist (``-n``, the default in pyproject.toml) the first worker that asks
    for it runs it in the session's common temporary directory, under a file lock; the
    others wait for the lock and reuse it (read only: tests that change a study clone it).
    """
    if worker_id == "master":                      # no xdist: this process's own directory
        root = tmp_path_factory.mktemp("reference")
    else:
        root = tmp_path_factory.getbasetemp().parent / "reference"
    with FileLock(f"{root}.lock"):
        record = root / "run.json"
        if record.is_file():
            p = Project.existing(root / "proj")
            p.result = subprocess.CompletedProcess(**json.loads(record.read_text()))
        else:
            p = Project(root / "proj")
            run = p.run()
            record.write_text(json.dumps(dict(args=run.args, returncode=run.returncode,
                                              stdout=run.stdout, stderr=run.stderr)))
            p.result = run
    assert_ok(p.result)
    return p
