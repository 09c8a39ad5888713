"""Issue 7, faults: a killed run, rerun with the same plain command, finishes the study unchanged.

One project copy goes through: ``snakemake --cores 2`` started, SIGTERM to its
process group while the identification runs (snakemake and its jobs, as a
terminal's Ctrl-C or a batch system's timeout would); the same command again,
SIGKILL to the group the moment the first simulation has written its output
(nothing can clean up; the job is done but Snakemake has not yet recorded it,
which leaves an "incomplete" marker on a complete file); the same command a
third time, to the end. After each kill no file under results/ may be partial;
at the end the tables must equal those of the uninterrupted reference run and
nothing temporary may be left.

Findings: SIGTERM is graceful (Snakemake removes the killed jobs' outputs and
exits 1); a plain rerun works. After SIGKILL a plain rerun used to stop with
IncompleteFilesException (asking for --rerun-incomplete) whenever the kill
fell between a job's last write and Snakemake's bookkeeping; the workflow
profile ``profiles/default`` now sets ``rerun-incomplete`` (safe because every
output is written atomically), so the plain command resumes.
"""

import signal
import time

import pytest
from wf_project import (TABLES, Project, differing, group_alive, kill_group, output_text,
                        partial_outputs, wait_for)

TIMEOUT = 600


def _kill_when(project, pattern, sig):
    """Start the study, send ``sig`` to its process group once results/<pattern> exists."""
    proc = project.start()
    res = project.file("results")
    seen = wait_for(lambda: any(res.glob(pattern)), TIMEOUT, proc, poll=0.01)
    kill_group(proc, sig)
    rc = proc.wait(timeout=TIMEOUT)
    # the group (snakemake and every job it started) is gone
    gone = wait_for(lambda: not group_alive(proc.pid), 60)
    return dict(seen=seen, rc=rc, gone=gone, partial=partial_outputs(project),
                incomplete=project.incomplete_markers(), report=project.file("results/REPORT.md")
                .exists(), output=proc.output.read_text())


@pytest.fixture(scope="module")
def resumed(tmp_path_factory):
    p = Project(tmp_path_factory.mktemp("resume") / "proj")
    t0 = time.monotonic()
    term = _kill_when(p, "fits/stiffness/*.json", signal.SIGTERM)
    kill = _kill_when(p, "runs/520kg/*.parquet", signal.SIGKILL)
    final = p.run(timeout=TIMEOUT)
    return dict(project=p, term=term, kill=kill, final=final, seconds=time.monotonic() - t0)


def test_sigterm_stops_the_run_leaving_no_partial_output(resumed):
    s = resumed["term"]
    assert s["seen"], s["output"][-3000:]
    assert s["rc"] != 0 and s["gone"]
    assert not s["report"]                      # stopped mid-run
    assert s["partial"] == {}
    assert s["incomplete"] == []                # Snakemake cleaned up what it had started
    assert "Removing output files of failed job" in s["output"] or \
        "Will exit after finishing currently running jobs" in s["output"]


def test_sigkill_stops_the_run_leaving_no_partial_output(resumed):
    s = resumed["kill"]
    assert s["seen"], s["output"][-3000:]
    assert s["rc"] == -signal.SIGKILL and s["gone"]
    assert not s["report"]
    assert s["partial"] == {}                   # atomic writes: complete or absent
    # the rerun after SIGTERM started without --rerun-incomplete or --unlock
    assert "Exception" not in s["output"].split("Building DAG of jobs...")[1].split("\n\n")[0]


def test_plain_rerun_finishes_with_the_results_of_an_uninterrupted_run(resumed, reference_run):
    p, final = resumed["project"], resumed["final"]
    text = output_text(final)
    assert final.returncode == 0, text[-5000:]
    assert "IncompleteFilesException" not in text and "LockException" not in text
    assert differing(reference_run, p, TABLES) == []
    assert p.outputs() == reference_run.outputs()
    assert p.stray_files() == [] and partial_outputs(p) == {}
    assert p.incomplete_markers() == []
