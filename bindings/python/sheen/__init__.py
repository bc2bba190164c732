"""Sheen from Python: compile RenderMan shaders, inspect them, and shade
numpy arrays of points under lights.

    import sheen
    plastic = sheen.compile_file("plastic.sl")
    g = sheen.grids.plane(32, 32)
    out = plastic.shade((32, 32), params={"Ks": 0.2},
                        lights=[sheen.Light(pointlight, {"from": (0, 0, -1)})], **g)
    out["Ci"]            # (32, 32, 3) float32

Arrays are float32: a flat batch of n points takes shape (n,) for floats
and (n, 3) for triples, a grid of (nu, nv) points (nv, nu) and (nv, nu, 3);
a value of one point's shape (a float, 3 numbers) is the same at every point.
"""
import json
from dataclasses import dataclass, field
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _sheen
from . import grids

__all__ = ["compile", "compile_file", "load", "Shader", "Light", "CompileError", "ShadingError", "grids", "version",
           "read_image", "write_image"]

version = _sheen.version

Diagnostic = Tuple[str, int, int, str, str]


class CompileError(Exception):
    """A shader did not compile. `.diagnostics` lists (file, line, column,
    severity, message) for every message, warnings and notes included."""

    def __init__(self, diagnostics: List[Diagnostic]):
        self.diagnostics = diagnostics
        super().__init__("\n".join(f"{f}:{l}:{c}: {s}: {m}" for f, l, c, s, m in diagnostics))


class ShadingError(RuntimeError):
    """Run-time errors of a shader, each with the shader's source line (`.errors`)."""

    def __init__(self, errors: List[str], outputs: Dict[str, Any]):
        self.errors = errors
        self.outputs = outputs  # what the run produced anyway
        super().__init__("\n".join(errors))


class Shader:
    """A compiled shader: `.name`, `.kind`, `.params` (as `sltell --json`
    reports them), `.needs` (what running it can reach)."""

    def __init__(self, native: "_sheen.Shader"):
        self._native = native
        info = json.loads(native.info_json)
        self.name: str = native.name
        self.kind: str = native.kind
        self.params: List[Dict[str, Any]] = info.get("parameters", [])
        self.needs: Dict[str, Any] = info.get("needs", {})
        self._param_types = {p["name"]: p for p in self.params}

    def __repr__(self):
        return f"<sheen.Shader {self.kind} {self.name!r}>"

    def write(self, path: str) -> None:
        """Writes the object file (.slo)."""
        self._native.write(path)

    def shade(self, n_or_shape: Union[int, Tuple[int, int]], params: Optional[Mapping[str, Any]] = None,
              lights: Sequence["Light"] = (), specialize: bool = True, math: str = "precise",
              **globals_: Any) -> Dict[str, np.ndarray]:
        """Shades a flat batch of n points, or a grid of (nu, nv) points
        (with derivatives from its neighbours), and returns every output:
        Ci, Oi, the output parameters, and P, N where the shader writes them.
        Globals (P, N, I, s, t, ...) and varying parameters are arrays of the
        shapes the module's docstring gives (Cs and Os are white and ncomps
        3 unless given; other globals not given are 0); parameters may be numbers,
        sequences, strings or arrays. Raises ShadingError on run-time errors."""
        if isinstance(n_or_shape, (tuple, list)):
            nu, nv = (int(x) for x in n_or_shape)
            grid = True
        else:
            nu, nv, grid = int(n_or_shape), 1, False
        shape = _Shape(nu, nv, grid)
        native_params = _params(self, params or {}, shape)
        native_lights = [l._native(shape) for l in lights]
        bound = dict(_DEFAULT_GLOBALS)
        bound.update(globals_)
        native_globals = [(name, _floats(name, value, shape, None)) for name, value in bound.items()]
        outputs, errors = _sheen.shade(self._native, nu, nv, grid, native_params, native_lights, native_globals,
                                       specialize, math)
        result = {name: shape.unpack(v) for name, v in outputs}
        if errors:
            raise ShadingError(errors, result)
        return result


@dataclass
class Light:
    """A light shader instance bound to what is shaded: its parameters, and
    its shader space as the row-major 4x4 matrix from the shaded points'
    space (current, camera) to it; None for the same space."""
    shader: Shader
    params: Mapping[str, Any] = field(default_factory=dict)
    space: Optional[Sequence[float]] = None

    def _native(self, shape: "_Shape") -> "_sheen.Light":
        if self.shader.kind != "light":
            raise ValueError(f"{self.shader.name!r} is a {self.shader.kind} shader, not a light")
        l = _sheen.Light()
        l.shader = self.shader._native
        l.params = _params(self.shader, self.params, shape)
        l.space = [] if self.space is None else [float(x) for x in np.asarray(self.space, np.float32).ravel()]
        return l


def compile(source: str, name: Optional[str] = None, include_paths: Sequence[str] = (),
            defines: Mapping[str, Any] = {}, opt: int = 2) -> Shader:
    """Compiles shader source text; `name` is the file name messages use."""
    return _compiled(source, name or "<string>", False, include_paths, defines, opt)


def compile_file(path: str, include_paths: Sequence[str] = (), defines: Mapping[str, Any] = {},
                 opt: int = 2) -> Shader:
    """Compiles a .sl file."""
    return _compiled(str(path), str(path), True, include_paths, defines, opt)


def load(path: str) -> Shader:
    """Reads a compiled object file (.slo)."""
    return Shader(_sheen.load(str(path)))


def read_image(path: str) -> np.ndarray:
    """An image file's pixels through OpenImageIO: float32 of shape
    (height, width, channels), the top row first."""
    return _sheen.read_image(str(path))


def write_image(path: str, pixels: Any) -> None:
    """Writes float pixels of shape (height, width[, channels]) to an image
    file of the format its extension names (.exr, .tif, .png, ...), through
    OpenImageIO."""
    a = np.asarray(pixels, dtype=np.float32)
    if a.ndim == 2:
        a = a[:, :, None]
    if a.ndim != 3:
        raise ValueError(f"an image is (height, width) or (height, width, channels), not {a.shape}")
    _sheen.write_image(str(path), np.ascontiguousarray(a))


def _compiled(source, name, is_file, include_paths, defines, opt):
    if opt not in (0, 1, 2):
        raise ValueError(f"opt must be 0, 1 or 2, not {opt!r}")
    flat = [k if v is None else f"{k}={v}" for k, v in dict(defines).items()]
    native, diagnostics = _sheen.compile(source, name, is_file, [str(p) for p in include_paths], flat, opt)
    if native is None:
        raise CompileError(diagnostics)
    return Shader(native)


@dataclass
class _Shape:
    nu: int
    nv: int
    grid: bool

    @property
    def n(self) -> int:
        return self.nu * self.nv

    def point_shapes(self, comps: int):
        """The array shapes of a per-point value of `comps` components."""
        tail = () if comps == 1 else (comps,)
        shapes = [(self.n,) + tail]
        if self.grid:
            shapes.append((self.nv, self.nu) + tail)
        return shapes

    def unpack(self, v: "_sheen.Value"):
        if v.strings:
            return list(v.strings) if v.varying else v.strings[0]
        a = v.floats()
        if not v.varying:
            return a[0] if a.size == 1 else a
        comps = a.size // self.n
        planes = a.reshape(comps, self.n)
        out = planes[0] if comps == 1 else planes.T.copy()
        return out.reshape((self.nv, self.nu) + out.shape[1:]) if self.grid else out


# What a renderer binds when a primitive says nothing: white, opaque, three colour samples.
_DEFAULT_GLOBALS = {"Cs": (1.0, 1.0, 1.0), "Os": (1.0, 1.0, 1.0), "ncomps": 3.0}
_TRIPLES = {"color", "point", "vector", "normal"}
_GLOBAL_COMPS = {"P": 3, "N": 3, "Ng": 3, "I": 3, "dPdu": 3, "dPdv": 3, "Cs": 3, "Os": 3, "E": 3, "Ps": 3,
                 "dPdtime": 3, "Ci": 3, "Oi": 3, "Cl": 3, "Ol": 3, "L": 3}


def _comps_of(ptype: str) -> int:
    base = ptype.split("[")[0].split()[-1]
    return 16 if base == "matrix" else 3 if base in _TRIPLES else 1


def _floats(name: str, value: Any, shape: _Shape, comps: Optional[int]) -> "_sheen.Value":
    """One value for every point (a number, or comps numbers), or an array
    of one per point, as component planes."""
    try:
        a = np.asarray(value, dtype=np.float32)
    except (TypeError, ValueError):
        raise ValueError(f"'{name}': {value!r} is not a number, a sequence of numbers or an array of them") from None
    if comps is None:
        comps = _GLOBAL_COMPS.get(name, 1)
    if a.size == comps or (a.ndim == 0 and comps == 1):
        return _sheen.Value.of_floats(np.ascontiguousarray(a.ravel()), False)
    for s in shape.point_shapes(comps):
        if a.shape == s:
            planes = a.reshape(shape.n, comps).T if comps > 1 else a.reshape(1, shape.n)
            return _sheen.Value.of_floats(np.ascontiguousarray(planes.ravel()), True)
    wanted = " or ".join(str(s) for s in shape.point_shapes(comps))
    raise ValueError(f"'{name}': an array of shape {a.shape} does not fit: give {comps} number(s) for every "
                     f"point, or an array of shape {wanted}")


def _params(shader: Shader, params: Mapping[str, Any], shape: _Shape):
    out = []
    for name, value in params.items():
        p = shader._param_types.get(name)
        if p is None:
            raise ValueError(f"shader {shader.name!r} has no parameter {name!r}")
        ptype = p.get("type", "float")
        if "string" in ptype:
            values = [value] if isinstance(value, str) else [str(v) for v in value]
            out.append((name, _sheen.Value.of_strings(values)))
            continue
        comps = _comps_of(ptype)
        length = p.get("arraylen", 0) or 1
        v = _floats(name, value, shape, comps * length)
        out.append((name, v))
    return out
