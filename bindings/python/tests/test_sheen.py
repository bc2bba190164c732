"""The Python module: compiling, parameters, every way of binding globals,
lights, run-time errors. Expected values come from the formulas, in numpy."""
import os

import numpy as np
import pytest

import sheen

STDLIB = os.environ.get("SHEEN_STDLIB", os.path.join(os.path.dirname(__file__), "../../../stdlib"))


def std(name):
    return sheen.compile_file(os.path.join(STDLIB, name + ".sl"))


def test_compile_error_lists_diagnostics():
    with pytest.raises(sheen.CompileError) as e:
        sheen.compile("surface s() {\n    Ci = nosuch;\n    float x = ;\n}\n", name="bad.sl")
    diags = e.value.diagnostics
    assert [(d[0], d[1], d[3]) for d in diags] == [("bad.sl", 2, "error"), ("bad.sl", 3, "error")]
    assert "nosuch" in diags[0][4]
    assert diags[0][2] == 10  # the column of 'nosuch'
    assert "bad.sl:2:10: error:" in str(e.value)


def test_warnings_do_not_stop_a_compile_and_opt_is_checked():
    s = sheen.compile("surface s(output float o = 0) { o = u; }")  # varying into an output without storage
    assert s.kind == "surface" and s.name == "s"
    with pytest.raises(ValueError):
        sheen.compile("surface s() {}", opt=3)


def test_defines_and_include_paths(tmp_path):
    (tmp_path / "k.h").write_text("#define K 0.25\n")
    s = sheen.compile("#include \"k.h\"\nsurface s(output varying float o = 0) { o = K * SCALE; }",
                      include_paths=[tmp_path], defines={"SCALE": 4})
    assert s.shade(2)["o"].tolist() == [1.0, 1.0]


def test_params_and_needs_are_sltells():
    p = std("plastic")
    assert p.kind == "surface" and p.name == "plastic"
    assert [x["name"] for x in p.params] == ["Ka", "Kd", "Ks", "roughness", "specularcolor"]
    assert p.params[4]["type"] == "color" and p.params[3]["default"] == [pytest.approx(0.1)]
    assert p.needs["calls_lights"] and "N" in p.needs["globals_read"]


def test_write_and_load_round_trip(tmp_path):
    p = std("matte")
    path = tmp_path / "matte.slo"
    p.write(str(path))
    q = sheen.load(str(path))
    assert q.name == "matte" and q.params == p.params


GLOBALS_SRC = """surface g(output varying float fs = 0; output varying point pp = 0) {
    fs = s * 10 + t;
    pp = P;
}"""


def test_every_global_binding_path():
    g = sheen.compile(GLOBALS_SRC)
    n = 6
    s = np.arange(n, dtype=np.float32)
    P = np.arange(3 * n, dtype=np.float32).reshape(n, 3)
    # A flat batch: (n,) and (n, 3), and one value for every point.
    out = g.shade(n, s=s, t=0.5, P=P)
    np.testing.assert_array_equal(out["fs"], s * 10 + 0.5)
    np.testing.assert_array_equal(out["pp"], P)
    out = g.shade(n, s=1.0, t=np.float32(2), P=(1, 2, 3))
    np.testing.assert_array_equal(out["fs"], np.full(n, 12.0))
    np.testing.assert_array_equal(out["pp"], np.tile([1, 2, 3], (n, 1)))
    # A grid: (nv, nu) and (nv, nu, 3), or the flat shapes; outputs come back as (nv, nu[, 3]).
    out = g.shade((3, 2), s=s.reshape(2, 3), t=s, P=P.reshape(2, 3, 3))
    assert out["fs"].shape == (2, 3) and out["pp"].shape == (2, 3, 3)
    np.testing.assert_array_equal(out["fs"].ravel(), s * 11)
    np.testing.assert_array_equal(out["pp"].reshape(n, 3), P)
    # float64 and lists are converted.
    out = g.shade(2, s=[1.0, 2.0], t=np.zeros(2), P=np.zeros((2, 3)))
    np.testing.assert_array_equal(out["fs"], [10, 20])


def test_shapes_that_do_not_fit_are_rejected_clearly():
    g = sheen.compile(GLOBALS_SRC)
    with pytest.raises(ValueError, match=r"'P': an array of shape \(4, 2\) does not fit"):
        g.shade(4, P=np.zeros((4, 2)))
    with pytest.raises(ValueError, match="no parameter 'nope'"):
        g.shade(4, params={"nope": 1})
    # What is no number at all is named, not left to numpy's message.
    with pytest.raises(ValueError, match=r"'t': 'high' is not a number"):
        g.shade(4, t="high")
    with pytest.raises(ValueError, match=r"'P': \[\(1, 2\), 3\] is not a number"):
        g.shade(4, P=[(1, 2), 3])


def test_varying_and_string_parameters():
    s = sheen.compile("""surface v(varying float k = 0; string name = "a";
                                   output varying float o = 0; output string echo = "") {
        o = k * 2; echo = concat(name, "!");
    }""")
    out = s.shade(3, params={"k": np.array([1, 2, 3], np.float32), "name": "key"})
    np.testing.assert_array_equal(out["o"], [2, 4, 6])
    assert out["echo"] == "key!"


def test_plastic_under_two_lights_matches_the_formulas():
    plastic, point, distant = std("plastic"), std("pointlight"), std("distantlight")
    nu, nv = 8, 5
    g = sheen.grids.plane(nu, nv)
    lights = [sheen.Light(point, {"from": (0.3, 0.4, -1.0), "intensity": 2.0}),
              sheen.Light(distant, {"from": (0, 0, 0), "to": (0.2, -0.1, 1.0)})]
    out = plastic.shade((nu, nv), params={"Ks": 0.4, "roughness": 0.2}, lights=lights,
                        Cs=(0.8, 0.5, 0.2), **{k: v for k, v in g.items() if k != "Cs"})
    P = g["P"].reshape(-1, 3).astype(np.float64)
    N = np.array([0.0, 0.0, -1.0])
    V = -P / np.linalg.norm(P, axis=1, keepdims=True)
    Ls = [(np.array([0.3, 0.4, -1.0]) - P, None), (np.broadcast_to(-np.array([0.2, -0.1, 1.0]), P.shape), 1.0)]
    diff = np.zeros((len(P), 1))
    spec = np.zeros((len(P), 1))
    for L, cl in Ls:
        Cl = 2.0 / np.sum(L * L, axis=1, keepdims=True) if cl is None else np.full((len(P), 1), cl)
        Ln = L / np.linalg.norm(L, axis=1, keepdims=True)
        cos = Ln @ N
        lit = (cos >= 0)[:, None]
        diff += np.where(lit, Cl * cos[:, None], 0)
        H = Ln + V
        H /= np.linalg.norm(H, axis=1, keepdims=True)
        spec += np.where(lit, Cl * np.maximum(H @ N, 0)[:, None] ** 5, 0)
    want = np.array([0.8, 0.5, 0.2]) * (0.5 * diff) + 0.4 * spec
    np.testing.assert_allclose(out["Ci"].reshape(-1, 3), want, rtol=1e-5, atol=1e-6)
    np.testing.assert_array_equal(out["Oi"].reshape(-1, 3), np.ones((nu * nv, 3)))


def test_a_light_must_be_a_light():
    with pytest.raises(ValueError, match="not a light"):
        std("matte").shade(1, lights=[sheen.Light(std("matte"))])


def test_run_time_errors_carry_the_source_line():
    s = sheen.compile("surface e(output varying float x = 0) {\n    float a[2] = {1, 2};\n"
                      "    x = a[u * 10];\n}\n", name="err.sl")
    with pytest.raises(sheen.ShadingError) as e:
        s.shade(4, u=np.array([0, 0.05, 0.5, 0.9], np.float32))
    assert e.value.errors and e.value.errors[0].startswith("err.sl:3: error:")
    assert e.value.outputs["x"].shape == (4,)


def test_grids_have_analytic_geometry():
    g = sheen.grids.sphere(9, 7, radius=2.0, center=(0, 0, 5))
    P, N = g["P"].reshape(-1, 3), g["N"].reshape(-1, 3)
    np.testing.assert_allclose(np.linalg.norm(P - [0, 0, 5], axis=1), 2.0, rtol=1e-6)
    inner = np.linalg.norm(N, axis=1) > 1e-3  # away from the poles
    outward = (P - [0, 0, 5])[inner] / 2.0
    np.testing.assert_allclose(N[inner] / np.linalg.norm(N[inner], axis=1, keepdims=True), outward, atol=1e-5)
    np.testing.assert_allclose(np.cross(g["dPdu"], g["dPdv"]), g["N"], rtol=1e-5, atol=1e-4)
    p = sheen.grids.plane(3, 2)
    assert p["P"].shape == (2, 3, 3) and p["P"][1, 2].tolist() == [1, 1, 1]


def test_images_round_trip_and_a_missing_file_raises(tmp_path):
    pixels = np.arange(2 * 3 * 3, dtype=np.float32).reshape(2, 3, 3) / 17
    sheen.write_image(tmp_path / "p.exr", pixels)
    np.testing.assert_array_equal(sheen.read_image(tmp_path / "p.exr"), pixels)
    with pytest.raises(RuntimeError, match="nosuch.exr"):
        sheen.read_image(tmp_path / "nosuch.exr")
    with pytest.raises(ValueError, match="height, width"):
        sheen.write_image(tmp_path / "q.exr", np.zeros(4))


TEXTURE_SRC = """
surface tex(string name = ""; output varying color c = 0; output varying float f = 0) {
    c = color texture(name, s, t, "filter", "box", "width", 0);
    f = float texture(name[1], s, t, "filter", "box", "width", 0);
}
"""


def test_a_texture_lookup_reads_the_texels(tmp_path):
    # A 4 x 2 image of distinct colours, looked up at its texel centres with
    # no filtering: every lookup is its texel (channel 1 for the float form).
    h, w = 2, 4
    texels = np.random.default_rng(7).random((h, w, 3), dtype=np.float32)
    path = tmp_path / "texels.exr"
    sheen.write_image(path, texels)
    jj, ii = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    s = ((ii + 0.5) / w).astype(np.float32).ravel()
    t = ((jj + 0.5) / h).astype(np.float32).ravel()
    out = sheen.compile(TEXTURE_SRC).shade(h * w, params={"name": str(path)}, s=s, t=t)
    np.testing.assert_allclose(out["c"], texels.reshape(-1, 3), rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(out["f"], texels.reshape(-1, 3)[:, 1], rtol=1e-6, atol=1e-6)



def test_a_lights_shader_space():
    # pointlight's default "from" is the origin of its shader space; a space
    # from current by z + 2 puts it at (0, 0, -2). matte at z = 1 facing the
    # eye: Ci = Cl cos = intensity / |L|^2 * (L . -z) / |L|, with L = from - P.
    matte, point = std("matte"), std("pointlight")
    nu, nv = 5, 4
    g = sheen.grids.plane(nu, nv)
    z_plus_2 = np.eye(4, dtype=np.float32)
    z_plus_2[3, 2] = 2  # row-major, points as rows: p' = p M
    P = g["P"].reshape(-1, 3).astype(np.float64)
    for space, at in ((z_plus_2, (0, 0, -2)), (None, (0, 0, 0))):
        out = matte.shade((nu, nv), params={"Ka": 0}, lights=[sheen.Light(point, {"intensity": 3}, space=space)], **g)
        L = np.array(at) - P
        l2 = np.sum(L * L, axis=1)
        want = 3 / l2 * (-L[:, 2]) / np.sqrt(l2)
        np.testing.assert_allclose(out["Ci"].reshape(-1, 3), np.repeat(want[:, None], 3, axis=1), rtol=1e-5)


DERIV_SRC = """surface d(output varying vector dPu = 0, dPv = 0; output varying float a = 0, lu = 0, lv = 0) {
    dPu = Du(P); dPv = Dv(P); a = area(P);
    float f = 3 * u + 2 * v;
    lu = Du(f); lv = Dv(f);
}"""


def test_derivatives_on_a_grid_from_its_neighbours():
    # sheen.grids.plane: P = (u, v, 1), so dP/du = (1, 0, 0) and dP/dv = (0, 1, 0).
    nu, nv = 6, 4
    out = sheen.compile(DERIV_SRC).shade((nu, nv), **sheen.grids.plane(nu, nv))
    n = nu * nv
    np.testing.assert_allclose(out["dPu"].reshape(n, 3), np.tile([1, 0, 0], (n, 1)), atol=1e-5)
    np.testing.assert_allclose(out["dPv"].reshape(n, 3), np.tile([0, 1, 0], (n, 1)), atol=1e-5)
    np.testing.assert_allclose(out["a"], np.full((nv, nu), 1 / ((nu - 1) * (nv - 1))), rtol=1e-5)
    np.testing.assert_allclose(out["lu"], np.full((nv, nu), 3.0), rtol=1e-5)
    np.testing.assert_allclose(out["lv"], np.full((nv, nu), 2.0), rtol=1e-5)


def test_derivatives_on_a_flat_batch_from_the_rates_given():
    # A batch has no neighbours: dPdu and dPdv (per point) and du, dv say how
    # P changes (docs/derivatives.md, "Flat batches"); u and v change by 1.
    d = sheen.compile(DERIV_SRC)
    rng = np.random.default_rng(3)
    n = 7
    P = rng.random((n, 3)).astype(np.float32)
    dPdu = rng.normal(size=(n, 3)).astype(np.float32)
    dPdv = rng.normal(size=(n, 3)).astype(np.float32)
    du, dv = 0.25, 0.125
    out = d.shade(n, P=P, dPdu=dPdu, dPdv=dPdv, du=du, dv=dv, u=rng.random(n), v=rng.random(n))
    np.testing.assert_allclose(out["dPu"], dPdu, rtol=1e-5, atol=1e-5)
    np.testing.assert_allclose(out["dPv"], dPdv, rtol=1e-5, atol=1e-5)
    want_area = np.linalg.norm(np.cross(dPdu.astype(np.float64), dPdv), axis=1) * du * dv
    np.testing.assert_allclose(out["a"], want_area, rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(out["lu"], np.full(n, 3.0), rtol=1e-5)
    np.testing.assert_allclose(out["lv"], np.full(n, 2.0), rtol=1e-5)
    # Without rates P keeps its value around each point: no change, so 0.
    still = d.shade(n, P=P)
    np.testing.assert_array_equal(still["dPu"], np.zeros((n, 3)))
    np.testing.assert_array_equal(still["a"], np.zeros(n))


def test_a_displacement_returns_the_P_and_N_it_writes():
    disp = sheen.compile("displacement push(float k = 0.5) { P += k * normalize(N); N = -N; }")
    nu, nv = 4, 3
    g = sheen.grids.sphere(nu, nv, radius=2.0, center=(0, 0, 5))
    out = disp.shade((nu, nv), params={"k": 0.25}, **g)
    assert out["P"].shape == out["N"].shape == (nv, nu, 3)
    N = g["N"].astype(np.float64)
    length = np.linalg.norm(N, axis=-1, keepdims=True)
    Nn = np.divide(N, length, out=np.zeros_like(N), where=length > 0)  # normalize(0) is 0 (docs/numerics.md)
    np.testing.assert_allclose(out["P"], g["P"] + 0.25 * Nn, rtol=1e-6, atol=1e-6)
    np.testing.assert_array_equal(out["N"], -g["N"])
    # A surface that writes neither gives only Ci and Oi.
    assert sorted(std("matte").shade((nu, nv), **g)) == ["Ci", "Oi"]


def test_sphere_derivatives_are_the_change_of_P():
    # Central differences of P along u and v (second order) against the
    # grid's dPdu and dPdv; s, t, u, v and du, dv as RI's sphere has them.
    nu, nv = 201, 101
    g = sheen.grids.sphere(nu, nv, radius=1.5, center=(1, 0, 4))
    P = g["P"].astype(np.float64)
    du, dv = 1 / (nu - 1), 1 / (nv - 1)
    assert g["du"] == np.float32(du) and g["dv"] == np.float32(dv)
    np.testing.assert_allclose((P[:, 2:] - P[:, :-2]) / (2 * du), g["dPdu"][:, 1:-1], rtol=1e-3, atol=1e-3)
    np.testing.assert_allclose((P[2:] - P[:-2]) / (2 * dv), g["dPdv"][1:-1], rtol=1e-3, atol=1e-3)
    u, v = np.meshgrid(np.linspace(0, 1, nu), np.linspace(0, 1, nv))
    for name, want in (("u", u), ("s", u), ("v", v), ("t", v)):
        np.testing.assert_allclose(g[name], want, atol=1e-7)
    # v = 0 and 1 are the poles (z -/+ radius), u = 0 is on +x.
    np.testing.assert_allclose(g["P"][0, :, 2], 4 - 1.5, atol=1e-6)
    np.testing.assert_allclose(g["P"][-1, :, 2], 4 + 1.5, atol=1e-6)
    np.testing.assert_allclose(g["P"][nv // 2, 0], [1 + 1.5, 0, 4], atol=1e-6)
