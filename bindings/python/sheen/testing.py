"""A unit-test harness for shader writers, made for pytest.

    from sheen.testing import assert_shades, assert_finite, check_params, shader_library

    shaders = shader_library("shaders/", include_paths=["include/"])   # a session fixture

    def test_rim_is_bright_at_the_edge(shaders):
        out = assert_finite(shaders("rim"), (16, 16), **sheen.grids.sphere(16, 16))
        ...

    def test_plastic_reference(shaders):
        assert_shades(shaders("plastic"), "ref/plastic.npy", (32, 32), params={"Ks": 0}, **grid)

Expectations are arrays, or files: .npy, or an image of any format
OpenImageIO reads (.exr, .tif, .png: a grid's output (nv, nu[, 3]) is an
nv x nu image, a batch's one row). A failure says where and by how much the
output differs and writes the output beside the reference (NAME.got.EXT)
and the difference (NAME.diff.npy, or NAME.diff.exr beside an image), so
that a changed look can be inspected, or accepted by copying the file over
the reference."""
import os
from typing import Any, Callable, Dict, Iterable, Mapping, Optional, Sequence, Union

import numpy as np

import sheen

__all__ = ["assert_shades", "assert_finite", "check_params", "shader_library"]


def _outputs(shader: "sheen.Shader", n_or_shape, params, lights, inputs) -> Dict[str, Any]:
    return shader.shade(n_or_shape, params=params or {}, lights=lights, **inputs)


def assert_shades(shader: "sheen.Shader", expected: Union[np.ndarray, str, os.PathLike], n_or_shape,
                  output: str = "Ci", rtol: float = 1e-5, atol: float = 1e-6,
                  params: Optional[Mapping[str, Any]] = None, lights: Sequence["sheen.Light"] = (),
                  **inputs: Any) -> np.ndarray:
    """Shades and compares one output with `expected` (an array or a .npy
    file) within rtol/atol, as numpy.testing.assert_allclose does. On a
    mismatch against a file, writes the output and the difference beside it.
    Returns the output."""
    got = np.asarray(_outputs(shader, n_or_shape, params, lights, inputs)[output])
    path = None
    if isinstance(expected, (str, os.PathLike)):
        path = os.fspath(expected)
        if not os.path.exists(path):
            _save(_beside(path, "got"), got)
            raise AssertionError(f"{path} does not exist; the output is in {_beside(path, 'got')}: "
                                 f"copy it there to accept it")
        expected = _load(path, got.shape)
    expected = np.asarray(expected, dtype=np.float32)
    if expected.shape != got.shape:
        raise AssertionError(f"{shader.name}: {output} has shape {got.shape}, the expectation {expected.shape}")
    bad = ~np.isclose(got, expected, rtol=rtol, atol=atol, equal_nan=True)
    if bad.any():
        where = np.argwhere(bad)
        first = tuple(int(x) for x in where[0])
        msg = (f"{shader.name}: {output} differs at {len(where)} of {bad.size} values (rtol={rtol}, atol={atol}); "
               f"first at {first}: got {float(got[first])}, expected {float(expected[first])}; "
               f"largest difference {float(np.nanmax(np.abs(got - expected))):.3g}")
        if path:
            _save(_beside(path, "got"), got)
            _save(_beside(path, "diff", diff=True), got - expected)
            msg += f"; wrote {_beside(path, 'got')} and {_beside(path, 'diff', diff=True)}"
        raise AssertionError(msg)
    return got


def assert_finite(shader: "sheen.Shader", n_or_shape, params: Optional[Mapping[str, Any]] = None,
                  lights: Sequence["sheen.Light"] = (), outputs: Optional[Iterable[str]] = None,
                  **inputs: Any) -> Dict[str, Any]:
    """Shades and checks that every float output (or those named) is finite
    everywhere: no NaN, no infinity. Returns the outputs."""
    out = _outputs(shader, n_or_shape, params, lights, inputs)
    for name in outputs or out:
        v = out[name]
        if isinstance(v, (str, list)):
            continue
        a = np.asarray(v)
        bad = ~np.isfinite(a)
        if bad.any():
            first = tuple(int(x) for x in np.argwhere(bad)[0])
            raise AssertionError(f"{shader.name}: {name} is not finite at {int(bad.sum())} values; "
                                 f"first at {first}: {float(a[first])}")
    return out


def check_params(shader: "sheen.Shader", expected: Mapping[str, Any]) -> None:
    """Checks a shader's parameter list: `expected` maps each parameter's
    name to its type ("float", "color", "string[2]", "output varying float",
    ...) or to a dict of the sltell fields to compare (type, default,
    storage, output, arraylen, space). Extra or missing parameters fail."""
    have = {p["name"]: p for p in shader.params}
    missing = [n for n in expected if n not in have]
    extra = [n for n in have if n not in expected]
    problems = []
    if missing:
        problems.append(f"missing {missing}")
    if extra:
        problems.append(f"not expected {extra}")
    for name, want in expected.items():
        p = have.get(name)
        if p is None:
            continue
        if isinstance(want, str):
            words = want.split()
            base = words[-1]
            arraylen = 0
            if "[" in base:
                base, n = base.rstrip("]").split("[")
                arraylen = int(n)
            fields = {"type": base, "arraylen": arraylen, "output": "output" in words}
            if "varying" in words or "uniform" in words:
                fields["storage"] = "varying" if "varying" in words else "uniform"
        else:
            fields = dict(want)
        for k, v in fields.items():
            got = p.get(k)
            same = np.allclose(got, v) if k == "default" and got is not None and v is not None else got == v
            if not same:
                problems.append(f"'{name}': {k} is {got!r}, not {v!r}")
    if problems:
        raise AssertionError(f"{shader.name}: " + "; ".join(problems))


def shader_library(path: Union[str, os.PathLike, Sequence[Union[str, os.PathLike]]],
                   include_paths: Sequence[str] = (), defines: Mapping[str, Any] = {}, opt: int = 2,
                   name: str = "shaders"):
    """A pytest fixture (session scope) named `name` that compiles a
    project's shaders once per session, each on first use, and gives them
    by name: `shaders("plastic")`. `path` is the shader path: a folder, a
    list of folders, or folders joined by os.pathsep ("shaders:lib/shaders")
    as a renderer's search path is; the first folder with NAME.sl has the
    shader, and #include searches every folder, then the include_paths. Assign it at a test module's top level or in
    conftest.py: `shaders = shader_library("shaders/")`."""
    import pytest

    folders = _search_path(path)

    @pytest.fixture(scope="session", name=name)
    def fixture() -> Callable[[str], "sheen.Shader"]:
        compiled: Dict[str, "sheen.Shader"] = {}

        def get(shader_name: str) -> "sheen.Shader":
            if shader_name not in compiled:
                sources = [os.path.join(f, shader_name + ".sl") for f in folders]
                source = next((s for s in sources if os.path.exists(s)), None)
                if source is None:
                    raise FileNotFoundError(f"no shader {shader_name!r} on the shader path: "
                                            f"none of {', '.join(sources)} exists")
                compiled[shader_name] = sheen.compile_file(source, include_paths=[*folders, *include_paths],
                                                           defines=defines, opt=opt)
            return compiled[shader_name]

        return get

    return fixture


def _search_path(path) -> list:
    """The folders of a shader path: one folder, a sequence of them, or a
    string of folders joined by os.pathsep."""
    if isinstance(path, (str, os.PathLike)):
        return [f for f in os.fspath(path).split(os.pathsep) if f]
    return [os.fspath(f) for f in path]


def _is_image(path: str) -> bool:
    return os.path.splitext(path)[1].lower() not in ("", ".npy")


def _beside(path: str, what: str, diff: bool = False) -> str:
    """NAME.what.EXT beside NAME.EXT; a difference beside an image is an
    .exr, which keeps negative values."""
    root, ext = os.path.splitext(path)
    if diff and _is_image(path):
        ext = ".exr"
    return f"{root}.{what}{ext or '.npy'}"


def _as_image(a: np.ndarray) -> np.ndarray:
    """An output as (rows, columns, channels): a grid's (nv, nu[, c]) as it
    is, a batch's (n[, c]) as one row."""
    a = np.asarray(a, dtype=np.float32)
    if a.ndim == 1 or (a.ndim == 2 and a.shape[1] == 3):
        a = a[None, ...]
    return a if a.ndim == 3 else a[:, :, None]


def _save(path: str, a: np.ndarray) -> None:
    if _is_image(path):
        sheen.write_image(path, _as_image(a))
    else:
        np.save(path, a)


def _load(path: str, shape) -> np.ndarray:
    if not _is_image(path):
        return np.load(path)
    image = sheen.read_image(path)
    if image.size != int(np.prod(shape)):
        raise AssertionError(f"{path} is {image.shape[1]}x{image.shape[0]} with {image.shape[2]} channels, "
                             f"which does not hold an output of shape {tuple(shape)}")
    return image.reshape(shape)
