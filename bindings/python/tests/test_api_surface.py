"""The module's surface as docs/python.md promises it: the signatures of
issue 14, a docstring on everything public, and type stubs (_sheen.pyi)
that name exactly what the native part defines."""
import ast
import inspect
import os

import sheen
import sheen.dask
import sheen.grids
import sheen.testing
from sheen import _sheen

PUBLIC = [sheen, sheen.grids, sheen.testing, sheen.dask]


def parameters(f):
    return [(p.name, p.default) for p in inspect.signature(f).parameters.values()]


def test_the_signatures_documented():
    empty = inspect.Parameter.empty
    assert parameters(sheen.compile) == [("source", empty), ("name", None), ("include_paths", ()),
                                         ("defines", {}), ("opt", 2)]
    assert parameters(sheen.compile_file) == [("path", empty), ("include_paths", ()), ("defines", {}), ("opt", 2)]
    assert parameters(sheen.load) == [("path", empty)]
    shade = inspect.signature(sheen.Shader.shade).parameters
    assert list(shade)[:4] == ["self", "n_or_shape", "params", "lights"]
    assert shade["globals_"].kind == inspect.Parameter.VAR_KEYWORD
    light = dict(parameters(sheen.Light))
    assert list(light) == ["shader", "params", "space"] and light["space"] is None
    assert parameters(sheen.grids.plane)[:2] == [("nu", empty), ("nv", empty)]
    assert parameters(sheen.grids.sphere)[:3] == [("nu", empty), ("nv", empty), ("radius", 1.0)]
    dask_shade = dict(parameters(sheen.dask.shade))
    assert list(dask_shade)[:2] == ["shader", "points"] and "params" in dask_shade and "chunks" in dask_shade
    assert [n for n, _ in parameters(sheen.testing.assert_shades)][:5] == ["shader", "expected", "n_or_shape",
                                                                         "output", "rtol"]


def test_everything_public_has_a_docstring():
    undocumented = []
    for module in PUBLIC:
        if not (module.__doc__ or "").strip():
            undocumented.append(module.__name__)
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.ismodule(obj) or not callable(obj):
                continue
            if not (obj.__doc__ or "").strip():
                undocumented.append(f"{module.__name__}.{name}")
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if not attr.startswith("_") and callable(member) and not (member.__doc__ or "").strip():
                        undocumented.append(f"{module.__name__}.{name}.{attr}")
    assert undocumented == []


def stub_names(tree):
    """Top-level names of a stub, and each class's names."""
    top, classes = set(), {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, ast.FunctionDef) and not item.name.startswith("_"):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign):
                    members.add(item.target.id)
            classes[node.name] = members
    return top, classes


def test_the_native_stubs_name_what_the_module_defines():
    path = os.path.join(os.path.dirname(_sheen.__file__), "_sheen.pyi")
    with open(path) as f:
        top, classes = stub_names(ast.parse(f.read()))
    native = {n for n in dir(_sheen) if not n.startswith("_")}
    assert top == native
    for cls, members in classes.items():
        assert members == {n for n in dir(getattr(_sheen, cls)) if not n.startswith("_")}, cls
