"""NME and NRME, known answers."""
import numpy as np
import pytest

import shr


def test_nme_of_identical_and_shifted_points():
    points = np.random.default_rng(1).random((19, 2)) * 200
    assert shr.nme(points, points, 80.0) == 0
    # Every point moved by (3, 4): a distance of 5, over omega.
    assert shr.nme(points + (3, 4), points, 80.0) == pytest.approx(5 / 80)
    np.testing.assert_allclose(shr.point_errors(points + (3, 4), points, 80.0), np.full(19, 5 / 80), rtol=1e-5)


def test_nrme_is_zero_at_the_true_pose_and_the_shift_away_from_it(entry):
    sample = shr.read_sample(str(entry))
    pose = sample.truth.pose
    assert shr.nrme(sample, pose) == pytest.approx(0, abs=1e-5)
    off = shr.Pose(pose.scale, pose.rotation, pose.translation + (0.05 * sample.omega, 0))
    assert shr.nrme(sample, off) == pytest.approx(0.05, abs=1e-4)  # every point moved by 0.05 omega


def test_nrme_needs_truth():
    sample = shr.Sample(np.zeros((64, 64, 3), np.uint8), id="bare")
    with pytest.raises(ValueError, match="sample 'bare' has no truth"):
        shr.nrme(sample, shr.Pose())
