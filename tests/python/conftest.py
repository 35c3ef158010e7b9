"""What the Python module's tests share: the source tree and the `couplet` CLI to compare with."""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


class Cli:
    """The `couplet` executable of the same build (COUPLET_CLI, set by CTest)."""

    def __init__(self, path: str) -> None:
        self.path = path

    def run(self, *args: str) -> subprocess.CompletedProcess:
        return subprocess.run([self.path, *args], cwd=ROOT, capture_output=True, text=True,
                              check=False)

    def json(self, *args: str):
        done = self.run(*args)
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)


@pytest.fixture(scope="session")
def cli() -> Cli:
    path = os.environ.get("COUPLET_CLI")
    if not path:
        pytest.fail("COUPLET_CLI must name the couplet executable (CTest sets it)")
    return Cli(path)


@pytest.fixture(autouse=True)
def in_root(monkeypatch):
    """Scenario paths in the tests are relative to the source tree, as in the docs."""
    monkeypatch.chdir(ROOT)
