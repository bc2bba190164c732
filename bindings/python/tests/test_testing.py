"""sheen.testing fails when it should, says where, and leaves the output beside the reference."""
import os

import numpy as np
import pytest

import sheen
from sheen.testing import assert_finite, assert_shades, check_params, shader_library

RAMP = sheen.compile("surface ramp(float k = 1; output varying float o = 0) { o = u * k; Ci = u; }")


def test_assert_shades_passes_and_fails_with_the_place(tmp_path):
    u = np.linspace(0, 1, 5, dtype=np.float32)
    assert_shades(RAMP, u, 5, output="o", u=u)
    with pytest.raises(AssertionError, match=r"o differs at 1 of 5 values.*first at \(4,\): got 2.0"):
        assert_shades(RAMP, u, 5, output="o", params={"k": 1}, u=np.where(u == 1, 2, u).astype(np.float32))


def test_assert_shades_against_a_file_writes_got_and_diff(tmp_path):
    u = np.linspace(0, 1, 4, dtype=np.float32)
    ref = tmp_path / "ramp.npy"
    with pytest.raises(AssertionError, match="does not exist"):
        assert_shades(RAMP, ref, 4, output="o", u=u)
    (tmp_path / "ramp.got.npy").rename(ref)  # accept it
    assert_shades(RAMP, ref, 4, output="o", u=u)
    with pytest.raises(AssertionError, match="wrote"):
        assert_shades(RAMP, ref, 4, output="o", params={"k": 2}, u=u)
    np.testing.assert_array_equal(np.load(tmp_path / "ramp.diff.npy"), u)


def test_assert_shades_against_an_image_writes_got_and_a_diff_image(tmp_path):
    # A 4 x 2 grid of u: the reference is an OpenEXR image read through OpenImageIO.
    g = sheen.grids.plane(4, 2)
    want = np.tile(np.linspace(0, 1, 4, dtype=np.float32), (2, 1))
    ref = tmp_path / "ramp.exr"
    with pytest.raises(AssertionError, match="does not exist"):
        assert_shades(RAMP, ref, (4, 2), output="o", **g)
    np.testing.assert_array_equal(sheen.read_image(tmp_path / "ramp.got.exr")[:, :, 0], want)
    (tmp_path / "ramp.got.exr").rename(ref)  # accept it
    assert_shades(RAMP, ref, (4, 2), output="o", **g)
    with pytest.raises(AssertionError, match="ramp.diff.exr"):
        assert_shades(RAMP, ref, (4, 2), output="o", params={"k": 3}, **g)
    np.testing.assert_allclose(sheen.read_image(tmp_path / "ramp.diff.exr")[:, :, 0], 2 * want)
    # An image that cannot hold the output says so.
    sheen.write_image(tmp_path / "small.exr", np.zeros((1, 2), dtype=np.float32))
    with pytest.raises(AssertionError, match="does not hold an output of shape"):
        assert_shades(RAMP, tmp_path / "small.exr", (4, 2), output="o", **g)


def test_assert_finite_finds_an_infinity():
    s = sheen.compile("surface n(output varying float o = 0) { o = u > 0.5 ? exp(u * 1000) : 1; }")
    assert_finite(s, 2, u=np.array([0, 0.25], np.float32))
    with pytest.raises(AssertionError, match=r"o is not finite at 1 values; first at \(1,\)"):
        assert_finite(s, 2, u=np.array([0, 1], np.float32))


def test_check_params():
    check_params(RAMP, {"k": "float", "o": "output varying float"})
    check_params(RAMP, {"k": {"type": "float", "default": [1.0]}, "o": "output float"})
    with pytest.raises(AssertionError, match=r"missing \['j'\]; not expected \['o'\]"):
        check_params(RAMP, {"k": "float", "j": "float"})
    with pytest.raises(AssertionError, match="'k': type is 'float', not 'color'"):
        check_params(RAMP, {"k": "color", "o": "output varying float"})


# A shader path of two folders (shader_path/first, then second), as a string a renderer would take.
SHADER_PATH = os.pathsep.join(os.path.join(os.path.dirname(__file__), "shader_path", f) for f in ("first", "second"))
on_path = shader_library(SHADER_PATH, name="on_path")


def test_the_library_fixture_searches_a_shader_path(on_path):
    assert on_path("twice").shade(1)["o"].tolist() == [1.0]  # the first folder's, not the second's
    assert on_path("late").shade(1)["o"].tolist() == [3.0]  # the second's, including a header of the first
    assert on_path("twice") is on_path("twice")  # compiled once
    with pytest.raises(FileNotFoundError, match="no shader 'nope' on the shader path"):
        on_path("nope")
