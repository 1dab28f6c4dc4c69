"""Shared fixtures: the CLI binary the Python results are compared with."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _cli_path() -> pathlib.Path:
    env = os.environ.get("SKEWWIND_CLI")
    if env:
        return pathlib.Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "skewwind"
        if p.exists():
            return p
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "--bin", "skewwind"], cwd=ROOT, check=True
    )
    return ROOT / "target" / "release" / "skewwind"


@pytest.fixture(scope="session")
def cli():
    """Run ``skewwind ARGS``: ``cli(*args)`` → stdout (checked), ``cli(*args, ok=False)`` →
    the completed process."""
    path = _cli_path()

    def run(*args, ok=True):
        p = subprocess.run([str(path), *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        if not ok:
            return p
        assert p.returncode == 0, p.stderr
        return p.stdout

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    def run(*args):
        return json.loads(cli(*args))

    return run
