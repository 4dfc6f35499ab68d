"""Shared fixtures: the `shr` command (SHR_CLI, set by CTest) and a synthetic dataset it
writes, so that Python's results can be compared with the command's."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("SHR_CLI")
    if not path:
        pytest.skip("SHR_CLI (the path of the shr command) is not set; CTest sets it")
    return path


@pytest.fixture(scope="session")
def dataset(cli, tmp_path_factory):
    """Two synthetic samples, 15 % of the face occluded, yaw within the default model's limit."""
    out = tmp_path_factory.mktemp("synth")
    run = subprocess.run([cli, "synth", "--count", "2", "--seed", "7", "--occlusion", "0.15",
                          "--out", str(out)], capture_output=True, text=True)
    if run.returncode != 0 and "face_mesh" in run.stderr:
        pytest.skip("the default face model (npm package) is not available here: " + run.stderr)
    assert run.returncode == 0, run.stderr
    return out


@pytest.fixture(scope="session")
def entry(dataset):
    """The first sample's JSON."""
    return sorted(dataset.glob("*.json"))[0]
