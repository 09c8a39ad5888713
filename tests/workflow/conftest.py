"""Fixtures of the workflow tests (helpers in ``wf_project.py``).

``project``: a fresh, not yet run copy of the project with the small config.
``reference_run``: the small study run once, uninterrupted, locally (session-scoped):
the reference the reproducibility, cluster and kill-and-resume tests compare with.
Every test in this directory carries the ``workflow`` marker.
"""

from pathlib import Path

import pytest
from wf_project import Project, assert_ok

HERE = Path(__file__).resolve().parent


def pytest_collection_modifyitems(items):
    for item in items:
        if Path(str(item.fspath)).resolve().parent == HERE:
            item.add_marker(pytest.mark.workflow)


@pytest.fixture
def project(tmp_path):
    """A fresh copy of the project with the small config (not run)."""
    return Project(tmp_path / "proj")


@pytest.fixture(scope="session")
def reference_run(tmp_path_factory):
    """The small study, run once uninterrupted with ``snakemake --cores 2``."""
    p = Project(tmp_path_factory.mktemp("reference") / "proj")
    run = p.run()
    assert_ok(run)
    p.result = run
    return p
