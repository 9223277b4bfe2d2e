"""Shared data for the Python tests: small datasets made by the CLI, to compare against.

CTest sets TRELLIS_BINARY, TRELLIS_SOURCE_DIR and TRELLIS_BUILD_DIR; run by hand,
    PYTHONPATH=build/python /usr/bin/python3 -m pytest src/python/tests
finds them from the repository layout.
"""
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("TRELLIS_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "../../.."))
BUILD_DIR = os.environ.get("TRELLIS_BUILD_DIR") or os.path.join(SOURCE_DIR, "build")
BINARY = os.environ.get("TRELLIS_BINARY") or os.path.join(BUILD_DIR, "src", "trellis")
SCENE = os.path.join(SOURCE_DIR, "scenes", "eval_reticular.yaml")
SENSOR = os.path.join(SOURCE_DIR, "sensors", "os1-128.yaml")
SEED = 5
COUNT = 3


def run_cli(*args):
    """Runs the trellis CLI; fails the test with its stderr when it fails."""
    done = subprocess.run([BINARY, *args], capture_output=True, text=True)
    assert done.returncode == 0, f"trellis {' '.join(args)}: {done.stderr}"
    return done.stdout


@pytest.fixture(scope="session")
def dataset_dir(tmp_path_factory):
    """`trellis generate` of the evaluation scene: 3 organized clouds in the sensor frame."""
    out = tmp_path_factory.mktemp("data") / "eval"
    run_cli("generate", "--scene", SCENE, "--sensor", SENSOR, "--count", str(COUNT), "--seed", str(SEED),
            "--out", str(out), "--threads", "2")
    return out


@pytest.fixture(scope="session")
def prediction_dir(dataset_dir, tmp_path_factory):
    """`trellis segment --config hybrid` of dataset_dir."""
    out = tmp_path_factory.mktemp("pred") / "hybrid"
    run_cli("segment", "--config", "hybrid", "--in", str(dataset_dir), "--out", str(out), "--threads", "2")
    return out
