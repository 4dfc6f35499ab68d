"""The score and the state of one hypothesis: the score rises as the SPs move onto the maps,
and the state of an aligned hypothesis is what state_descriptor.h says it is."""
import numpy as np
import pytest

import shr

FP_BITS = 19 * 20  # the FP descriptors lead tau: 20 bits per FP
SPS = [6, 11, 18]  # the default SensiblePoints' FPs


def test_the_score_is_highest_with_the_sps_where_the_maps_peak(entry):
    sample = shr.read_sample(str(entry))
    on_peaks = sample.truth.fps[SPS]  # the true FPs, where the visible FPs' maps peak
    best = shr.score(sample, on_peaks)
    assert best.valid and best.score.s > 0
    for shift in [(10, 0), (-10, 0), (0, 10), (0, -10)]:
        assert shr.score(sample, on_peaks + shift).score.s < best.score.s, shift


def test_the_initial_hypothesis_scores_as_the_registration_scored_it(entry):
    sample = shr.read_sample(str(entry))
    trace = shr.register(sample, "greedy", iterations=1, steps=1)
    initial = shr.score(sample, trace.init.positions, visible=trace.visible)
    assert initial.score.s == pytest.approx(trace.initial.score.s, rel=1e-6)
    np.testing.assert_allclose(initial.pose.matrix, trace.initial.pose.matrix, rtol=1e-5)
    # Its state is the state before the first move.
    np.testing.assert_allclose(shr.state(sample, initial.pose, visible=trace.visible),
                               trace.moves[0].state, atol=1e-5)


def aligned_maps(sample, fps, sigma=1.3):
    """Noise-free FP maps with a Gaussian peak exactly under each of `fps` (image pixels)."""
    t = sample.fp_map_to_image
    to_map = np.linalg.inv(t[:, :2])
    v, u = np.mgrid[0:80, 0:80].astype(np.float32)
    maps = np.empty((19, 80, 80), np.float32)
    for k, p in enumerate(fps):
        cu, cv = to_map @ (p - t[:, 2])
        maps[k] = np.exp(-((u - cu) ** 2 + (v - cv) ** 2) / (2 * sigma ** 2))
    return maps


def test_the_state_of_an_aligned_hypothesis(entry):
    read = shr.read_sample(str(entry))
    pose = read.truth.pose
    fps, nfps = shr.project(read, pose)
    assert fps.shape == (19, 2) and nfps.shape == (21, 2)
    sample = shr.Sample(read.image, aligned_maps(read, fps), read.nfp_maps, roi=read.roi)
    sample.truth = read.truth
    everything = np.ones(19, bool)
    tau = shr.state(sample, pose, visible=everything)
    assert tau.shape == (544,)
    # On a peak every sample of the pattern is lower than the centre: all FP bits are 0.
    assert tau[:FP_BITS].sum() == 0
    # The z-scores of the projected FPs' x (and y) are centred and of unit variance.
    z = tau[-38:].reshape(19, 2)
    np.testing.assert_allclose(z.mean(axis=0), 0, atol=1e-4)
    np.testing.assert_allclose((z ** 2).mean(axis=0), 1, atol=1e-3)
    # 9 pixels off, the pattern's samples towards the peaks are higher: many bits are set.
    off = shr.Pose(pose.scale, pose.rotation, pose.translation + (9, 0))
    assert shr.state(sample, off, visible=everything)[:FP_BITS].sum() > 20
    # An FP judged occluded contributes zeros whatever its map says.
    hidden = everything.copy()
    hidden[[2, 13]] = False
    tau_hidden = shr.state(sample, off, visible=hidden)[:FP_BITS].reshape(19, 20)
    assert tau_hidden[2].sum() == 0 and tau_hidden[13].sum() == 0
