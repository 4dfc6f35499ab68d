"""The module never maps libtorch: importing it and registering with the greedy policy and
the policy networks (their Eigen inference) keep it out of the process."""
import numpy as np

import shr


def mapped_files():
    with open("/proc/self/maps") as maps:
        return {line.split()[-1] for line in maps if "/" in line}


def test_importing_and_registering_maps_no_libtorch(entry):
    trace = shr.register(shr.read_sample(str(entry)), "greedy", iterations=1)
    assert len(trace.moves) == 90 and np.isfinite(trace.best.score.s)
    shr.register(shr.read_sample(str(entry)), "network", iterations=1)
    files = mapped_files()
    assert any("shr." in f for f in files)  # the check sees the module's own file
    assert not [f for f in files if "libtorch" in f or "libc10" in f]
