"""couplet.run / read_run / verify: a short depot run as agent processes, read back."""

import os
import subprocess
from pathlib import Path

import pytest

import couplet

TICKS = 300


@pytest.fixture(scope="module")
def depot_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("depot") / "run"
    return couplet.run("configs/depot-small.json", out, ticks=TICKS, report=False)


def test_short_depot_run_is_ok_and_verified(depot_run):
    assert depot_run.ok
    assert depot_run.summary["ticks"] == TICKS
    assert depot_run.summary["clock"] == "lockstep"
    assert [a["exit"] for a in depot_run.summary["agents"]] == ["ok", "ok"]
    assert depot_run.verification.ok
    assert depot_run.verification.violations == []


def test_read_run_gives_every_trace_line(depot_run):
    r = couplet.read_run(depot_run.run_dir)
    lines = Path(depot_run.run_dir, "trace.jsonl").read_text().splitlines()
    assert len(r.events) == len(lines)
    assert r.events[0]["event"] == "run" and r.events[-1]["event"] == "end"
    assert r.summary == depot_run.summary
    assert r.verification.report == depot_run.verification.report
    agents = {e["agent"] for e in r.events if e.get("agent")}
    assert agents == {"c1", "k1"}
    assert max(e["tick"] for e in r.events) <= TICKS


def test_verify_again_agrees(depot_run):
    v = couplet.verify(depot_run.run_dir)
    assert v.ok and v.verdict == depot_run.verification.verdict
    assert v.report["tasks"] == depot_run.verification.report["tasks"]


def test_a_torn_trace_is_an_error_naming_the_line(depot_run, tmp_path):
    bad = tmp_path / "bad"
    bad.mkdir()
    lines = Path(depot_run.run_dir, "trace.jsonl").read_text().splitlines()
    lines[2] = lines[2].replace('"event"', '"evnt"')
    (bad / "trace.jsonl").write_text("\n".join(lines) + "\n")
    (bad / "summary.json").write_text(Path(depot_run.run_dir, "summary.json").read_text())
    with pytest.raises(couplet.Error, match=r"trace.jsonl:3"):
        couplet.read_run(bad)


def test_bad_run_options_raise_the_cli_message(cli, tmp_path):
    with pytest.raises(couplet.Error) as caught:
        couplet.run("configs/depot-small.json", tmp_path / "x", ticks=0)
    done = cli.run("run", "configs/depot-small.json", "-o", str(tmp_path / "y"), "--ticks", "0")
    assert done.stderr == f"couplet run: {caught.value}\n"


def test_a_missing_agent_binary_raises_the_cli_message(cli, tmp_path, monkeypatch):
    monkeypatch.delenv("COUPLET_AGENT", raising=False)
    with pytest.raises(couplet.Error) as caught:
        couplet.run("configs/depot-small.json", tmp_path / "x", ticks=5, agent="/nonexistent")
    assert "COUPLET_AGENT" not in os.environ  # put back as it was
    env = dict(os.environ, COUPLET_AGENT="/nonexistent")
    done = subprocess.run([cli.path, "run", "configs/depot-small.json", "-o", str(tmp_path / "y"),
                           "--ticks", "5"], env=env, capture_output=True, text=True, check=False)
    assert done.returncode == 2
    assert done.stderr.endswith(f"couplet run: {caught.value}\n")
    assert "/nonexistent" in str(caught.value)
