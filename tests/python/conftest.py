# Shared helpers for the Python module's tests: the CLI to compare with and small input files.
# CTest sets PYTHONPATH (build/python) and SDM_CLI (build/sdm); run by hand, both default to build/.
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, os.environ.get("SDM_PYTHON_DIR", str(ROOT / "build" / "python")))
CLI = os.environ.get("SDM_CLI", str(ROOT / "build" / "sdm"))


def run_cli(*args, check=True):
    """Runs the sdm CLI; returns the finished process (stdout and stderr as text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"sdm {' '.join(map(str, args))} failed ({done.returncode}): {done.stderr}")
    return done


def cli_error(*args):
    """The one-line message the CLI prints for bad input (exit code 2)."""
    done = run_cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().splitlines()[-1]


@pytest.fixture(scope="session")
def files(tmp_path_factory):
    """A sphere:L2 template and an ellipsoid:L3 target as OFF files, written by the CLI."""
    folder = tmp_path_factory.mktemp("inputs")
    template, target = folder / "sphere.off", folder / "ellipsoid.off"
    run_cli("primitive", "sphere:L2", "-o", template)
    run_cli("primitive", "ellipsoid:L3", "-o", target)
    return {"template": template, "target": target, "folder": folder}
