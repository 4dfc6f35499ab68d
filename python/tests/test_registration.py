"""Registration from Python is the `shr register` command's: the same sample (read from disk,
or made from NumPy arrays) gives the same trace."""
import json
import subprocess
import threading
import time

import numpy as np
import pytest

import shr


def command_trace(cli, entry, policy, out):
    subprocess.run([cli, "register", str(entry), "--policy", policy, "--trace", str(out), "--quiet"],
                   check=True, capture_output=True)
    (path,) = out.glob("*.trace.json")
    return json.loads(path.read_text())


def assert_same_pose(pose, expected):
    assert pose.scale == pytest.approx(expected["scale"], rel=1e-6)
    np.testing.assert_allclose(pose.rotation, expected["rotation"], atol=1e-6)
    np.testing.assert_allclose(pose.translation, expected["translation"], rtol=1e-6)


@pytest.mark.parametrize("policy", ["network", "greedy"])
def test_the_trace_is_the_commands(cli, entry, tmp_path, policy):
    expected = command_trace(cli, entry, policy, tmp_path)
    trace = shr.register(shr.read_sample(str(entry)), policy=policy)
    assert trace.policy == expected["policy"] == policy
    assert len(trace.moves) == len(expected["moves"]) == 3 * 30 * 4  # N T1 T2
    assert trace.actions == [m["action"] for m in expected["moves"]]
    assert trace.best_move == expected["best_move"]
    assert trace.best.score.s == pytest.approx(expected["best"]["score"]["s"], rel=1e-6)
    assert_same_pose(trace.best.pose, expected["best"]["pose"])
    np.testing.assert_allclose(trace.scores, [m["score"]["s"] for m in expected["moves"]], rtol=1e-6)
    np.testing.assert_array_equal(trace.visible, expected["visible"])
    np.testing.assert_allclose(trace.detected_fps, expected["detected_fps"], rtol=1e-6)
    assert trace.fp_vis.score.s == pytest.approx(expected["fp_vis"]["score"]["s"], rel=1e-6)
    assert trace.init.method == expected["init"]["method"]
    # The per-move arrays are the moves' own values.
    move = trace.moves[trace.best_move]
    assert move.score.s == trace.scores[trace.best_move] == trace.best.score.s
    np.testing.assert_array_equal(trace.states[7], trace.moves[7].state)
    np.testing.assert_array_equal(trace.best_sp_positions, move.sp_positions)
    assert trace.states.shape == (360, 544) and trace.score_terms.shape == (360, 3)
    assert (trace.rewards[:30] == trace.scores[:30] - trace.initial.score.s).all()


def test_a_sample_made_from_arrays_registers_as_the_one_read(entry):
    read = shr.read_sample(str(entry))
    made = shr.Sample(read.image.copy(), read.fp_maps.copy(), read.nfp_maps.copy(), id=read.id,
                      roi=read.roi)
    # The synthetic world's maps cover the image: the default transform.
    np.testing.assert_allclose(made.fp_map_to_image, read.fp_map_to_image, rtol=1e-6)
    made.truth = read.truth  # its own shape, as the command registers it
    a, b = shr.register(read), shr.register(made)
    assert a.actions == b.actions
    assert a.best.score.s == b.best.score.s
    np.testing.assert_array_equal(a.best.pose.matrix, b.best.pose.matrix)


def test_a_registration_set_up_once_is_the_same_as_one_call(entry):
    sample = shr.read_sample(str(entry))
    registration = shr.Registration(iterations=2, steps=10)
    once = registration.register(sample, "greedy")
    assert len(once.moves) == 3 * 10 * 2
    assert once.scores.tolist() == shr.register(sample, "greedy", iterations=2, steps=10).scores.tolist()


def test_the_random_policy_follows_its_seed(entry):
    sample = shr.read_sample(str(entry))
    first = shr.register(sample, "random", seed=4, iterations=1)
    assert first.actions == shr.register(sample, "random", seed=4, iterations=1).actions
    assert first.actions != shr.register(sample, "random", seed=5, iterations=1).actions


def test_the_traces_file_reads_back_as_written(entry, tmp_path):
    trace = shr.register(shr.read_sample(str(entry)), "greedy", iterations=1)
    path = str(tmp_path / "t.trace.json")
    shr.write_trace(path, trace)
    again = shr.read_trace(path)
    assert again.actions == trace.actions
    np.testing.assert_array_equal(again.scores, trace.scores)


def test_other_threads_run_while_a_registration_does(entry):
    sample = shr.read_sample(str(entry))
    # 100 iterations of greedy moves: about 0.1 s inside C++.
    worker = threading.Thread(target=shr.register, args=(sample, "greedy"), kwargs={"iterations": 100})
    start = time.perf_counter()
    worker.start()
    ticks = [start]
    while worker.is_alive():  # Python work on this thread, timed
        ticks.append(time.perf_counter())
    took = ticks[-1] - start
    # Held, the GIL would stop this loop for the whole registration.
    assert took > 0.05 and max(np.diff(ticks)) < took / 2, (took, max(np.diff(ticks)))
