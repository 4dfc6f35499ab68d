"""Bad input gives a clear Python error naming the argument, what it expects and what it got."""
import numpy as np
import pytest

import shr

IMAGE = np.zeros((160, 160, 3), np.uint8)
FP = np.zeros((19, 80, 80), np.float32)
NFP = np.zeros((21, 80, 80), np.float32)


def test_map_dtypes_and_shapes_are_named():
    with pytest.raises(ValueError, match=r"fp_maps: expected an array of shape \[19, N, N\] and dtype "
                                         r"float32, got \[19, 80, 80\] float64"):
        shr.Sample(IMAGE, FP.astype(np.float64), NFP)
    with pytest.raises(ValueError, match=r"nfp_maps: .*got \[19, 80, 80\] float32"):
        shr.Sample(IMAGE, FP, FP)
    with pytest.raises(ValueError, match=r"image: expected an array of shape \[N, N, 3\] and dtype "
                                         r"uint8, got \[160, 160\] uint8"):
        shr.Sample(IMAGE[:, :, 0], FP, NFP)
    with pytest.raises(ValueError, match=r"image: .*float32"):
        shr.Sample(IMAGE.astype(np.float32), FP, NFP)
    with pytest.raises(ValueError, match=r"fp_map_to_image: .*\[2, 3\].*got \[3, 3\]"):
        shr.Sample(IMAGE, FP, NFP, fp_map_to_image=np.eye(3))


def test_bad_map_values_are_named():
    bad = FP.copy()
    bad[3, 1, 1] = np.nan
    with pytest.raises(ValueError, match="fp_maps: map 3 holds NaN or Inf"):
        shr.Sample(IMAGE, bad, NFP)
    with pytest.raises(ValueError, match="fp_maps: the map-to-image transform is singular"):
        shr.Sample(IMAGE, FP, NFP, fp_map_to_image=np.zeros((2, 3)))
    with pytest.raises(ValueError, match="fp_maps: no image to cover"):
        shr.Sample(None, FP, NFP)


def test_landmark_shapes_are_named():
    with pytest.raises(ValueError, match=r"fps: expected an array of shape \[19, 2\].*got \[2, 19\]"):
        shr.Truth(np.zeros((2, 19)), np.zeros((21, 2)))
    with pytest.raises(ValueError, match=r"truth: .*\[3, 2\].*got \[4, 2\]"):
        shr.nme(np.zeros((3, 2)), np.zeros((4, 2)), 1.0)
    with pytest.raises(ValueError, match=r"predicted: .*real numbers, got \[3, 2\] <U1"):
        shr.nme(np.full((3, 2), "a"), np.zeros((3, 2)), 1.0)
    with pytest.raises(ValueError, match="not positive"):
        shr.nme(np.zeros((3, 2)), np.zeros((3, 2)), 0.0)


def test_registration_arguments_are_named():
    sample = shr.Sample(IMAGE, FP, NFP)
    with pytest.raises(ValueError, match="policy: 'sideways' is none of network, greedy, random"):
        shr.register(sample, "sideways")
    with pytest.raises(TypeError, match="unknown setting 'iteration'; the settings are"):
        shr.register(sample, "greedy", iteration=3)
    with pytest.raises(TypeError, match="setting 'steps': str does not convert"):
        shr.register(sample, "greedy", steps="many")
    with pytest.raises(ValueError, match="sp_positions: .*\\[3, 2\\].*got \\[2, 2\\]"):
        shr.score(sample, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="visible: .*\\[19\\].*got \\[18\\]"):
        shr.state(sample, shr.Pose(), visible=np.ones(18, bool))
    without_maps = shr.Sample(IMAGE)
    with pytest.raises(ValueError, match="the sample has no fp_maps"):
        shr.detected_fps(without_maps)
