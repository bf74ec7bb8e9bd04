"""Shared paths and helpers of the Python tests: the repository's examples and the test
data of the Rust crate (the same URDFs as the Rust suite), and the servolab CLI binary when
one is built (to compare messages)."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "examples"
SCENARIOS = EXAMPLES / "scenarios"
DATA = REPO / "crates" / "servolab" / "tests" / "data"
ERD = DATA / "example-robot-data"
UR5 = ERD / "ur_description--ur5_robot.urdf"
PANDA = ERD / "panda_description--panda.urdf"


def cli_binary():
    """The servolab CLI: $SERVOLAB_BIN, a built target/{release,debug}/servolab, or on PATH."""
    env = os.environ.get("SERVOLAB_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = REPO / "target" / profile / "servolab"
        if p.exists():
            return str(p)
    return shutil.which("servolab")


def cli_error(*args, cwd=None):
    """The one error line the CLI prints for ``args`` (without the ``error: `` prefix), and
    its exit code; None when no CLI is built."""
    exe = cli_binary()
    if exe is None:
        return None
    out = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd, timeout=120)
    lines = [l for l in out.stderr.splitlines() if l.startswith("error: ")]
    return (lines[-1][len("error: "):] if lines else out.stderr.strip()), out.returncode


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
