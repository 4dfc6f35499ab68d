"""The sample format from Python: a round trip keeps every array exactly, arrays are views
both ways, and maps built with NumPy get the documented default transform."""
import gc

import numpy as np
import pytest

import shr


def assert_same_sample(a, b):
    assert a.id == b.id
    np.testing.assert_array_equal(a.image, b.image)
    np.testing.assert_array_equal(a.fp_maps, b.fp_maps)
    np.testing.assert_array_equal(a.nfp_maps, b.nfp_maps)
    np.testing.assert_array_equal(a.fp_map_to_image, b.fp_map_to_image)
    np.testing.assert_array_equal(a.nfp_map_to_image, b.nfp_map_to_image)
    assert a.roi == b.roi


def test_read_write_read_keeps_every_array(entry, tmp_path):
    first = shr.read_sample(str(entry))
    assert first.image.shape == (256, 256, 3) and first.image.dtype == np.uint8
    assert first.fp_maps.shape == (19, 80, 80) and first.fp_maps.dtype == np.float32
    assert first.nfp_maps.shape == (21, 80, 80)
    again = shr.read_sample(shr.write_sample(str(tmp_path), first))
    assert_same_sample(first, again)
    np.testing.assert_array_equal(first.truth.fps, again.truth.fps)
    np.testing.assert_array_equal(first.truth.nfps, again.truth.nfps)
    np.testing.assert_allclose(first.truth.pose.matrix, again.truth.pose.matrix, rtol=1e-6)
    np.testing.assert_array_equal(first.truth.fp_visible, again.truth.fp_visible)
    assert first.truth.fps.shape == (19, 2) and first.truth.nfps.shape == (21, 2)


def test_a_sample_made_with_numpy_round_trips(tmp_path):
    rng = np.random.default_rng(3)
    image = rng.integers(0, 256, (120, 100, 3), dtype=np.uint8)
    fp = rng.random((19, 40, 40), dtype=np.float32)
    nfp = rng.random((21, 40, 40), dtype=np.float32)
    fps, nfps = rng.random((19, 2)) * 100, rng.random((21, 2)) * 100
    made = shr.Sample(image, fp, nfp, id="made", face_box=(10, 20, 80, 80),
                      truth=shr.Truth(fps, nfps, shr.Pose.from_angles(2.0, 20, -5, 3, (50, 60))))
    again = shr.read_sample(shr.write_sample(str(tmp_path), made))
    assert_same_sample(made, again)
    np.testing.assert_array_equal(again.truth.fps, fps.astype(np.float32))
    assert again.truth.pose.yaw == pytest.approx(20, abs=1e-3)


def test_arrays_are_views_both_ways():
    fp = np.zeros((19, 80, 80), np.float32)
    nfp = np.zeros((21, 80, 80), np.float32)
    image = np.zeros((160, 160, 3), np.uint8)
    s = shr.Sample(image, fp, nfp)
    assert np.shares_memory(s.fp_maps, fp) and np.shares_memory(s.image, image)
    fp[4, 10, 20] = 0.5  # the sample sees the caller's array
    assert s.fp_maps[4, 10, 20] == 0.5
    assert shr.detected_fps(s)[4] == pytest.approx((2 * 20 + 0.5, 2 * 10 + 0.5))


def test_maps_read_from_disk_are_one_buffer_that_outlives_the_sample(entry):
    s = shr.read_sample(str(entry))
    a, b = s.fp_maps, s.fp_maps
    assert np.shares_memory(a, b)  # no copy per access
    total = float(a.sum())
    del s, b
    gc.collect()
    assert float(a.sum()) == total


def test_default_transforms_cover_the_face_box_or_the_image():
    fp = np.zeros((19, 80, 80), np.float32)
    nfp = np.zeros((21, 80, 80), np.float32)
    # 80 map pixels over the 160 pixels from (100, 50): map pixel (0, 0) is the centre of
    # image pixels 100-101 and 50-51.
    boxed = shr.Sample(None, fp, nfp, face_box=(100, 50, 160, 160))
    np.testing.assert_allclose(boxed.fp_map_to_image, [[2, 0, 100.5], [0, 2, 50.5]])
    assert boxed.roi == (100, 50, 160, 160) and boxed.omega == pytest.approx(160)
    whole = shr.Sample(np.zeros((320, 240, 3), np.uint8), fp, nfp)
    np.testing.assert_allclose(whole.nfp_map_to_image, [[3, 0, 1], [0, 4, 1.5]])
    assert whole.roi == (0, 0, 240, 320)


def test_a_missing_file_is_named():
    with pytest.raises(RuntimeError, match="no_such_sample.json"):
        shr.read_sample("/nonexistent/no_such_sample.json")
