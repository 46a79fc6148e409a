"""Shared fixtures of the Python tests: the momav module, the CLI binary to
compare against, the repository and ../shared/reference (tests that need it
skip when it is absent). ctest runs these with PYTHONPATH=build/python and
MOMAV_EXE=build/momav (python/CMakeLists.txt)."""
import json
import os
import pathlib
import subprocess

import pytest

import momav  # noqa: F401  (fails loudly when PYTHONPATH does not hold the module)

REPO = pathlib.Path(__file__).resolve().parents[2]


def momav_exe():
    exe = os.environ.get("MOMAV_EXE") or str(REPO / "build" / "momav")
    if not os.path.exists(exe):
        pytest.skip(f"the momav CLI ({exe}) is not built")
    return exe


def run_cli(*args, check=True):
    """Runs `momav ARGS...` from the repository root; returns the CompletedProcess."""
    p = subprocess.run([momav_exe(), "-q", *map(str, args)], cwd=REPO, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"momav {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def run_cli_json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


@pytest.fixture
def shared_reference():
    env = os.environ.get("MOMAV_SHARED_REFERENCE")
    path = pathlib.Path(env) if env else REPO.parent / "shared" / "reference"
    if not path.is_dir():
        pytest.skip("../shared/reference is absent")
    return path


@pytest.fixture
def repo():
    return REPO
