"""The command line's limits hold in Python too: settings outside the ranges of `shr register`'s
flags, maps past the map-side cap, a truth that is no face's, a name with a NUL byte and a
write over a user's files are refused, each naming the setting or the name."""
import numpy as np
import pytest

import shr

IMAGE = np.zeros((160, 160, 3), np.uint8)
FP = np.zeros((19, 80, 80), np.float32)
NFP = np.zeros((21, 80, 80), np.float32)


@pytest.mark.parametrize("settings, message", [
    ({"iterations": 10000, "steps": 1000}, r"iterations \(T2\) is 10000; it must be 1 to 100"),
    ({"iterations": 10**9}, r"iterations \(T2\) is 1000000000; it must be 1 to 100"),
    ({"steps": 0}, r"steps \(T1\) is 0; it must be 1 to 1000"),
    ({"step": float("inf")}, r"step \(epsilon2\) is inf; it must be 0.0001 to 0.5"),
    ({"blur": -1}, r"blur is -1; it must be 0 to 20"),
    ({"blur": 1e9}, r"blur is 1e\+09; it must be 0 to 20"),
    ({"weights": (0.21, float("nan"), 0.19)}, r"lambda2 \(weights\) is nan; it must be 0 to 1"),
    ({"sps": [6, 6]}, r"sps: FP 6 is named twice"),
    ({"peak_sigma": 0.0}, r"peak sigma is 0; it must be 0.05 to 10"),
    ({"peak": "soft-argmax"}, r"setting 'peak': peak decoding 'soft-argmax': expected dark or argmax"),
    ({"model": "face\0.json"}, r"setting 'model' holds a NUL byte: 'face\\x00.json'"),
])
def test_settings_outside_the_command_lines_ranges_are_named(settings, message):
    with pytest.raises(ValueError, match=message):
        shr.Registration(**settings)


def test_maps_past_the_map_side_cap_are_refused():
    wide = np.zeros((19, 513, 513), np.float32)
    with pytest.raises(ValueError, match="fp_maps: maps of 513x513 pixels; at most 512 a side are read"):
        shr.Sample(IMAGE, wide, NFP)


def test_a_truth_that_is_no_faces_is_named():
    fps, nfps = np.zeros((19, 2)), np.zeros((21, 2))
    bad = fps.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="truth.fps point 3 is not finite"):
        shr.Truth(bad, nfps)
    mirror = shr.Pose(1.0, np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match=r"truth.pose.rotation is a reflection \(determinant -1\)"):
        shr.Truth(fps, nfps, mirror)
    with pytest.raises(ValueError, match="truth.pose.scale must be positive and finite"):
        shr.Sample(IMAGE, FP, NFP, truth=shr.Truth(fps, nfps, shr.Pose(scale=0.0)))
    edited = shr.Truth(fps, nfps)
    edited.nfps = np.full((21, 2), np.inf)  # a copy: checked when it is given to a sample
    sample = shr.Sample(IMAGE, FP, NFP)
    with pytest.raises(ValueError, match="truth.nfps point 0 is not finite"):
        sample.truth = edited
    assert sample.truth is None


def test_names_with_a_nul_byte_are_refused_and_printed_escaped(tmp_path):
    with pytest.raises(ValueError, match=r"id holds a NUL byte: 'a\\x00b'"):
        shr.Sample(IMAGE, FP, NFP, id="a\0b")
    sample = shr.Sample(IMAGE, FP, NFP, id="ok")
    with pytest.raises(ValueError, match=r"id holds a NUL byte: 'ok\\x00'"):
        sample.id = "ok\0"
    assert sample.id == "ok"
    written = shr.write_sample(str(tmp_path), sample)
    with pytest.raises(ValueError, match=r"path holds a NUL byte: '.*ok.json\\x00.png'"):
        shr.read_sample(written + "\0.png")
    with pytest.raises(ValueError, match=r"folder holds a NUL byte"):
        shr.write_sample(str(tmp_path) + "\0/elsewhere", sample)
    with pytest.raises(ValueError, match=r"folder holds a NUL byte"):
        shr.list_dataset(str(tmp_path) + "\0x")


def test_write_sample_replaces_only_its_own_files(tmp_path):
    users = tmp_path / "users"
    users.mkdir()
    (users / "notes.txt").write_text("mine")
    sample = shr.Sample(IMAGE, FP, NFP, id="notes")
    with pytest.raises(RuntimeError, match="holds files that are not a dataset in the sample format"):
        shr.write_sample(str(users), sample)
    data = tmp_path / "data"
    data.mkdir()
    shr.write_sample(str(data), sample)
    shr.write_sample(str(data), sample)  # its own files again
    (data / "photo.png").write_text("mine")
    with pytest.raises(RuntimeError, match=r"photo.png: is no file of sample photo's entry"):
        shr.write_sample(str(data), shr.Sample(IMAGE, FP, NFP, id="photo"))
    assert (data / "photo.png").read_text() == "mine"
    assert (users / "notes.txt").read_text() == "mine" and not (users / "notes.json").exists()
