"""sheen.dask on a LocalCluster of two worker processes gives what one
in-process shade gives, to the bit."""
import os

# dask and distributed are installed by scripts/install-deps.sh: a missing
# one fails these tests rather than skipping them.
import dask.array as dask_array
import distributed
import numpy as np
import pytest

import sheen
import sheen.dask

STDLIB = os.environ.get("SHEEN_STDLIB", os.path.join(os.path.dirname(__file__), "../../../stdlib"))


def test_two_workers_give_the_in_process_result():
    plastic = sheen.compile_file(os.path.join(STDLIB, "plastic.sl"))
    light = sheen.Light(sheen.compile_file(os.path.join(STDLIB, "pointlight.sl")), {"from": (0, 0, -1)})
    n = 20000
    rng = np.random.default_rng(7)
    P = (rng.random((n, 3)) + [0, 0, 1]).astype(np.float32)
    N = np.tile(np.float32([0, 0, -1]), (n, 1))
    u = rng.random(n).astype(np.float32)
    want = plastic.shade(n, params={"Ks": 0.3}, lights=[light], P=P, I=P, N=N, Ng=N)["Ci"]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            Ci = sheen.dask.shade(plastic, dask_array.from_array(P, chunks=(3000, 3)), params={"Ks": 0.3},
                                  lights=[light], chunks=5000, I=P, N=N, Ng=N)
            assert Ci.shape == (n, 3) and Ci.numblocks == (4, 1)
            got = Ci.compute()
            # Each worker loaded each shader once for its chunks (four chunks,
            # two shaders): its cache holds at most the two, and it is where
            # the work was loaded from.
            cached = client.run(lambda: sorted(__import__("sheen.dask", fromlist=["_loaded"])._loaded))
            assert len(cached) == 2
            assert all(len(keys) <= 2 for keys in cached.values()), cached
            assert max(len(keys) for keys in cached.values()) == 2, cached
            ramp = sheen.compile("surface r(output varying float o = 0) { o = u * 2 + zcomp(P); }")
            o = sheen.dask.shade(ramp, P, output="o", chunks=7000, u=u).compute()
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(o, u * 2 + P[:, 2])


def test_outputs_must_be_floats_or_triples():
    s = sheen.compile("surface s(output string name = \"\") { }")
    with pytest.raises(ValueError, match="not string 'name'"):
        sheen.dask.shade(s, np.zeros((4, 3), np.float32), output="name")
    with pytest.raises(ValueError, match="no output 'nope'"):
        sheen.dask.shade(s, np.zeros((4, 3), np.float32), output="nope")


# A frame with what tiles must not change: semi-transparency, a wide
# gaussian filter reaching across tile edges, jittered samples, and a
# level-of-detail dissolve (stochastic per sample).
TILED_SCENE = """Format 48 32 1
PixelSamples 3 3
PixelFilter "gaussian" 2.5 2.5
Projection "perspective" "fov" [40]
Quantize "rgba" 0 0 0 0
Display "frame.exr" "file" "rgba"
Translate 0 0 6
WorldBegin
  Color [0.8 0.4 0.2]
  Sphere 1.2 -1.2 1.2 360
  AttributeBegin Translate 1.5 0.5 1 Color [0.2 0.5 0.9] Opacity [0.5 0.5 0.5] Torus 0.6 0.25 0 360 360 AttributeEnd
  AttributeBegin
    Translate -1.8 -0.6 -1 Detail [-0.5 0.5 -0.5 0.5 -0.8 0.8]
    AttributeBegin DetailRange [0 0 100 200] Color [0 1 0] Cylinder 0.5 -0.8 0.8 300 AttributeEnd
    AttributeBegin DetailRange [100 200 1e38 1e38] Color [1 0 1] Sphere 0.5 -0.5 0.5 360 AttributeEnd
  AttributeEnd
  Polygon "P" [-4 -2 3  4 -2 3  4 2 3  -4 2 3]
WorldEnd
"""

SLRENDER = os.environ.get("SHEEN_SLRENDER") or os.path.join(os.path.dirname(sheen.__file__), "..", "..", "bin",
                                                            "slrender")


def test_render_tiles_on_two_workers_equals_the_whole_frame(tmp_path):
    import subprocess

    rib = tmp_path / "scene.rib"
    rib.write_text(TILED_SCENE)
    subprocess.run([SLRENDER, str(rib)], cwd=tmp_path, check=True)
    whole = sheen.read_image(tmp_path / "frame.exr")
    (tmp_path / "frame.exr").rename(tmp_path / "whole.exr")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            with distributed.get_task_stream(client) as stream:
                out = sheen.dask.render_tiles(str(rib), tiles=5, slrender=SLRENDER)
    assert out == str(tmp_path / "frame.exr")
    merged = sheen.read_image(out)
    assert merged.shape == whole.shape == (32, 48, 4)
    np.testing.assert_array_equal(merged, whole)  # bit for bit
    tile_tasks = [t for t in stream.data if "_render_tile" in str(t["key"])]
    assert len(tile_tasks) == 5 and len({t["worker"] for t in tile_tasks}) == 2


def test_render_tiles_reports_a_failing_tile(tmp_path):
    rib = tmp_path / "bad.rib"
    rib.write_text(TILED_SCENE.replace("Sphere 1.2", 'Surface "no_such_shader" Sphere 1.2'))
    with pytest.raises(RuntimeError, match="no_such_shader"):
        sheen.dask.render_tiles(str(rib), tiles=2, slrender=SLRENDER)
