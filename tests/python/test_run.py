"""run(): the whole job as `robotour run`, summary.json as a dict."""
import json

import robotour
from conftest import cli

VOLATILE = {"timing", "seconds", "created", "solve_seconds", "host"}


def strip(d):
    # Wall times and the run's own folder differ between two runs; everything else must not.
    if isinstance(d, dict):
        return {k: strip(v) for k, v in d.items() if k not in VOLATILE and not k.endswith("_s")}
    if isinstance(d, list):
        return [strip(v) for v in d]
    return d


def test_run_matches_the_cli(tmp_path, source):
    job = f"{source}/jobs/paper8.yaml"
    summary = robotour.run(job, threads=2, out=str(tmp_path / "api"), cache="none")
    cli("run", job, "--threads", 2, "--out", tmp_path / "cli", "--cache", "none")
    with open(tmp_path / "cli" / "summary.json") as f:
        theirs = json.load(f)
    with open(tmp_path / "api" / "summary.json") as f:
        assert json.load(f) == summary
    assert strip(summary) == strip(theirs)
    assert (tmp_path / "api" / "report.md").exists()
