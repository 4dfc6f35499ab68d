"""The README's Python example runs as printed, on a sample made by the command it shows."""
import os
import pathlib
import re
import subprocess
import sys

import pytest


def readme_example():
    text = pathlib.Path(os.environ["SHR_README"]).read_text()
    section = text.split("## Use it from Python", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_example_runs(cli, tmp_path):
    if "SHR_README" not in os.environ:
        pytest.skip("SHR_README (the README's path) is not set; CTest sets it")
    subprocess.run([cli, "synth", "--count", "1", "--out", "data"], cwd=tmp_path, check=True,
                   capture_output=True)
    run = subprocess.run([sys.executable, "-c", readme_example()], cwd=tmp_path, capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert len(lines) == 3 and lines[0].startswith("best s ") and "of 360" in lines[0], run.stdout
    assert lines[1].startswith("pose: yaw ")
