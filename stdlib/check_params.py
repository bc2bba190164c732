#!/usr/bin/env python3
"""Check that `sltell --json` reports the parameters each standard shader declares.

For every stdlib/*.sl the shader's formal parameter list is read straight from
the source text by the small parser below (independent of slc), and compared
with what `sltell --json <shaders>/<name>.slo` says: name, type, storage class,
output flag, array length and default value.  One line is printed per
mismatch, then `check-params: N passed, N failed` (counted per shader); the
exit status is 1 if anything failed.

    check_params.py --sltell BIN --shaders DIR --sources DIR
    check_params.py --self-test
"""

import argparse
import json
import math
import re
import subprocess
import sys
from pathlib import Path

SHADER_TYPES = ("surface", "light", "volume", "displacement", "imager")
# Parameter types and the number of floats in one value (string: one string).
TYPE_SIZES = {"float": 1, "string": 1, "color": 3, "point": 3,
              "vector": 3, "normal": 3, "matrix": 16}
TRIPLES = ("color", "point", "vector", "normal")
# The space a triple is in when none is written.
DEFAULT_SPACES = {"color": "rgb", "point": "current", "vector": "current",
                  "normal": "current", "matrix": "current"}
TOLERANCE = 1e-5
IDENTITY = [1.0 if r == c else 0.0 for r in range(4) for c in range(4)]


class SourceError(Exception):
    pass


class NotConstant(Exception):
    """The default is an expression this checker does not evaluate."""


# ---------------------------------------------------------------- lexer

TOKEN_RE = re.compile(r"""
      (?P<ws>\s+)
    | (?P<linecomment>//[^\n]*)
    | (?P<blockcomment>/\*.*?\*/)
    | (?P<string>"(?:\\.|[^"\\\n])*")
    | (?P<number>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
    | (?P<ident>[A-Za-z_]\w*)
    | (?P<punct>.)
""", re.VERBOSE | re.DOTALL)


def unescape(literal):
    """The value of a quoted RSL string literal (C escapes)."""
    body = literal[1:-1]
    simple = {"n": "\n", "t": "\t", "r": "\r", "b": "\b", "f": "\f",
              "v": "\v", "a": "\a", "\\": "\\", '"': '"', "'": "'"}
    out, i = [], 0
    while i < len(body):
        ch = body[i]
        if ch != "\\" or i + 1 == len(body):
            out.append(ch)
            i += 1
            continue
        nxt = body[i + 1]
        octal = re.match(r"[0-7]{1,3}", body[i + 1:])
        if octal:
            out.append(chr(int(octal.group(0), 8)))
            i += 1 + len(octal.group(0))
        else:
            out.append(simple.get(nxt, nxt))
            i += 2
    return "".join(out)


def tokenize(text):
    """Tokens as (kind, text) pairs; comments and preprocessor lines dropped."""
    tokens, pos, line_start = [], 0, True
    while pos < len(text):
        if line_start and text[pos] == "#":
            # A preprocessor directive, with its backslash continuations.
            end = pos
            while True:
                end = text.find("\n", end)
                if end < 0:
                    end = len(text)
                    break
                if text[end - 1] != "\\":
                    break
                end += 1
            pos = end
            continue
        m = TOKEN_RE.match(text, pos)
        kind, value = m.lastgroup, m.group(0)
        pos = m.end()
        if kind in ("ws", "linecomment", "blockcomment"):
            if "\n" in value:
                line_start = True
            continue
        if kind == "punct" and value == '"':
            raise SourceError("unterminated string literal")
        line_start = False
        tokens.append((kind, value))
    return tokens


# ------------------------------------------------- constant expressions

class Value:
    """A constant: a float, a tuple of floats (with a space), a string or an array."""

    def __init__(self, kind, data, space=None):
        self.kind = kind          # "num", "tuple", "str" or "array"
        self.data = data          # float, list of floats, str, list of Value
        self.space = space


def arith(op, a, b):
    if a.kind == "num" and b.kind == "num":
        return Value("num", apply_op(op, a.data, b.data))
    if a.kind in ("num", "tuple") and b.kind in ("num", "tuple"):
        xs = a.data if a.kind == "tuple" else None
        ys = b.data if b.kind == "tuple" else None
        n = len(xs) if xs is not None else len(ys)
        if xs is not None and ys is not None and len(xs) != len(ys):
            raise NotConstant("tuple size mismatch")
        if (a.space or b.space):
            raise NotConstant("arithmetic on a space-qualified value")
        xs = xs if xs is not None else [a.data] * n
        ys = ys if ys is not None else [b.data] * n
        return Value("tuple", [apply_op(op, x, y) for x, y in zip(xs, ys)])
    raise NotConstant("arithmetic on %s and %s" % (a.kind, b.kind))


def apply_op(op, x, y):
    if op == "+":
        return x + y
    if op == "-":
        return x - y
    if op == "*":
        return x * y
    if y == 0:
        raise NotConstant("division by zero")
    return x / y


FUNCTIONS = {
    "radians": math.radians, "degrees": math.degrees,
    "sin": math.sin, "cos": math.cos, "tan": math.tan,
    "sqrt": math.sqrt, "exp": math.exp, "abs": abs,
    "floor": math.floor, "ceil": math.ceil,
}


class ExprParser:
    """Evaluates one constant default expression given as a token list."""

    def __init__(self, tokens):
        self.toks = tokens
        self.i = 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else (None, None)

    def take(self, text=None):
        kind, value = self.peek()
        if kind is None or (text is not None and value != text):
            raise NotConstant("expected %r" % text)
        self.i += 1
        return kind, value

    def parse(self):
        value = self.additive()
        if self.i != len(self.toks):
            raise NotConstant("unexpected %r" % (self.peek()[1],))
        return value

    def additive(self):
        value = self.multiplicative()
        while self.peek()[1] in ("+", "-"):
            op = self.take()[1]
            value = arith(op, value, self.multiplicative())
        return value

    def multiplicative(self):
        value = self.unary()
        while self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            value = arith(op, value, self.unary())
        return value

    def unary(self):
        if self.peek()[1] == "-":
            self.take()
            return arith("*", Value("num", -1.0), self.unary())
        if self.peek()[1] == "+":
            self.take()
            return self.unary()
        return self.primary()

    def primary(self):
        kind, value = self.peek()
        if kind == "number":
            self.take()
            return Value("num", float(value))
        if kind == "string":
            self.take()
            return Value("str", unescape(value))
        if kind == "ident" and value in TYPE_SIZES and value != "string":
            return self.cast()
        if kind == "ident" and value == "PI":
            self.take()
            return Value("num", math.pi)
        if kind == "ident" and value in FUNCTIONS:
            self.take()
            self.take("(")
            arg = self.additive()
            self.take(")")
            if arg.kind != "num":
                raise NotConstant("%s of a non-float" % value)
            return Value("num", float(FUNCTIONS[value](arg.data)))
        if value == "(":
            self.take()
            items = [self.additive()]
            while self.peek()[1] == ",":
                self.take()
                items.append(self.additive())
            self.take(")")
            if len(items) == 1:
                return items[0]
            if any(item.kind != "num" for item in items) or len(items) not in (3, 16):
                raise NotConstant("tuple of %d items" % len(items))
            return Value("tuple", [item.data for item in items])
        if value == "{":
            self.take()
            items = [self.additive()]
            while self.peek()[1] == ",":
                self.take()
                items.append(self.additive())
            self.take("}")
            return Value("array", items)
        raise NotConstant("not a constant: %r" % (value,))

    def cast(self):
        typename = self.take()[1]
        space = None
        if self.peek()[0] == "string":
            space = unescape(self.take()[1])
        operand = self.unary()
        return coerce(typename, operand, space)


def coerce(typename, value, space=None):
    """Convert a constant to typename, as initialisation or a cast does."""
    if value.kind == "array":
        raise NotConstant("array where a single value is expected")
    if typename == "string":
        if value.kind != "str":
            raise NotConstant("string parameter with a non-string default")
        return value
    if value.kind == "str":
        raise NotConstant("%s parameter with a string default" % typename)
    if space is None:
        space = value.space
    elif value.space is not None and value.space != space:
        raise NotConstant("re-cast of a space-qualified value")
    if typename == "float":
        if value.kind != "num":
            raise NotConstant("float parameter with a tuple default")
        return value
    if typename == "matrix":
        if value.kind == "num":
            return Value("tuple", [value.data * x for x in IDENTITY], space)
        if len(value.data) != 16:
            raise NotConstant("matrix from a %d-tuple" % len(value.data))
        return Value("tuple", list(value.data), space)
    if value.kind == "num":
        return Value("tuple", [value.data] * 3, space)
    if len(value.data) != 3:
        raise NotConstant("%s from a %d-tuple" % (typename, len(value.data)))
    return Value("tuple", list(value.data), space)


# --------------------------------------------------------------- shader

def split_top(tokens, separator):
    """Split a token list at separators outside (), [] and {}."""
    parts, current, depth = [], [], 0
    for tok in tokens:
        if tok[1] in ("(", "[", "{"):
            depth += 1
        elif tok[1] in (")", "]", "}"):
            depth -= 1
        if depth == 0 and tok[1] == separator:
            parts.append(current)
            current = []
        else:
            current.append(tok)
    parts.append(current)
    return parts


def find_shader(tokens):
    """(shader type, name, formal-list tokens) of the file's shader definition."""
    depth = 0
    for i, (kind, value) in enumerate(tokens):
        if value == "{":
            depth += 1
        elif value == "}":
            depth -= 1
        elif (depth == 0 and kind == "ident" and value in SHADER_TYPES
              and i + 2 < len(tokens) and tokens[i + 1][0] == "ident"
              and tokens[i + 2][1] == "("):
            level, j = 0, i + 2
            while j < len(tokens):
                if tokens[j][1] == "(":
                    level += 1
                elif tokens[j][1] == ")":
                    level -= 1
                    if level == 0:
                        return value, tokens[i + 1][1], tokens[i + 3:j]
                j += 1
            raise SourceError("unbalanced parentheses in the formal list")
    raise SourceError("no shader definition found")


def parse_declarator(decl, typename, storage, output):
    if not decl or decl[0][0] != "ident":
        raise SourceError("expected a parameter name")
    param = {"name": decl[0][1], "type": typename, "storage": storage,
             "output": output, "arraylen": None}
    rest = decl[1:]
    if rest and rest[0][1] == "[":
        close = next((k for k, tok in enumerate(rest) if tok[1] == "]"), None)
        if close is None:
            raise SourceError("unterminated array length of %s" % param["name"])
        length = rest[1:close]
        if len(length) != 1 or length[0][0] != "number":
            raise SourceError("array length of %s is not a number" % param["name"])
        param["arraylen"] = int(float(length[0][1]))
        rest = rest[close + 1:]
    if not rest:
        raise SourceError("parameter %s has no default" % param["name"])
    if rest[0][1] != "=" or len(rest) < 2:
        raise SourceError("unexpected %r after %s" % (rest[0][1], param["name"]))
    param["default"], param["space"] = evaluate_default(rest[1:], param)
    return param


def evaluate_default(tokens, param):
    """(flat default list or None when not constant, space or None)."""
    try:
        value = ExprParser(tokens).parse()
        if param["arraylen"] is None:
            value = coerce(param["type"], value)
            values, space = value_list(value), value.space
        else:
            if value.kind != "array" or len(value.data) != param["arraylen"]:
                raise NotConstant("array default of the wrong length")
            elements = [coerce(param["type"], item) for item in value.data]
            spaces = {item.space for item in elements}
            if len(spaces) > 1:
                raise NotConstant("array elements in different spaces")
            values = [x for item in elements for x in value_list(item)]
            space = spaces.pop() if spaces else None
        return values, space
    except NotConstant:
        return None, None


def value_list(value):
    if value.kind == "num":
        return [value.data]
    if value.kind == "str":
        return [value.data]
    return list(value.data)


def parse_shader_source(text):
    """{"kind", "name", "parameters": [...]} of the shader defined in text."""
    kind, name, formal_tokens = find_shader(tokenize(text))
    params = []
    for formal in split_top(formal_tokens, ";"):
        if not formal:
            continue
        output, storage, k = False, "uniform", 0
        while k < len(formal) and formal[k][1] in ("output", "uniform", "varying", "extern"):
            if formal[k][1] == "output":
                output = True
            elif formal[k][1] in ("uniform", "varying"):
                storage = formal[k][1]
            k += 1
        if k >= len(formal) or formal[k][1] not in TYPE_SIZES:
            raise SourceError("expected a type in the formal list, got %r"
                              % (formal[k][1] if k < len(formal) else "end",))
        typename = formal[k][1]
        for decl in split_top(formal[k + 1:], ","):
            params.append(parse_declarator(decl, typename, storage, output))
    return {"kind": kind, "name": name, "parameters": params}


# ----------------------------------------------------------- comparison

def same_default(expected, actual, typename):
    if not isinstance(actual, list) or len(actual) != len(expected):
        return False
    for e, a in zip(expected, actual):
        if typename == "string":
            if a != e:
                return False
        elif isinstance(a, bool) or not isinstance(a, (int, float)):
            return False
        elif abs(a - e) > TOLERANCE * max(1.0, abs(e)):
            return False
    return True


def show(values):
    if values is None:
        return "none"
    return "[" + ", ".join(json.dumps(v) if isinstance(v, str) else "%g" % v
                           for v in values) + "]"


def compare(source, told):
    """Mismatch messages between the source's view and sltell's JSON."""
    problems = []
    if told.get("kind") != source["kind"]:
        problems.append("kind is %r, the source says %r" % (told.get("kind"), source["kind"]))
    if told.get("name") != source["name"]:
        problems.append("name is %r, the source says %r" % (told.get("name"), source["name"]))
    told_params = told.get("parameters")
    if not isinstance(told_params, list):
        return problems + ["no parameter list in the sltell output"]
    by_name = {p.get("name"): p for p in told_params if isinstance(p, dict)}
    source_names = [p["name"] for p in source["parameters"]]
    for extra in (n for n in by_name if n not in source_names):
        problems.append("parameter %s is not in the source" % extra)
    present = [p.get("name") for p in told_params
               if isinstance(p, dict) and p.get("name") in source_names]
    if present != [n for n in source_names if n in by_name]:
        problems.append("parameter order is %s, the source has %s"
                        % (present, source_names))
    for want in source["parameters"]:
        name = want["name"]
        got = by_name.get(name)
        if got is None:
            problems.append("parameter %s is missing" % name)
            continue
        where = "parameter %s: " % name
        if got.get("type") != want["type"]:
            problems.append(where + "type %r, expected %r" % (got.get("type"), want["type"]))
            continue
        if got.get("storage") != want["storage"]:
            problems.append(where + "storage %r, expected %r"
                            % (got.get("storage"), want["storage"]))
        if bool(got.get("output")) != want["output"] or not isinstance(
                got.get("output", False), (bool, int)):
            problems.append(where + "output %r, expected %r"
                            % (got.get("output"), want["output"]))
        arraylen = got.get("arraylen")
        if want["arraylen"] is None:
            if arraylen not in (None, 0):
                problems.append(where + "arraylen %r, expected not an array" % (arraylen,))
        elif arraylen != want["arraylen"]:
            problems.append(where + "arraylen %r, expected %d" % (arraylen, want["arraylen"]))
        if want["default"] is None:
            if not got.get("computed"):
                problems.append(where + "default %s is not marked computed"
                                % show(got.get("default")))
            continue
        if not same_default(want["default"], got.get("default"), want["type"]):
            problems.append(where + "default %s, expected %s"
                            % (show(got.get("default")), show(want["default"])))
        space = got.get("space")
        if want["space"] is None:
            if space not in (None, "", DEFAULT_SPACES.get(want["type"])):
                problems.append(where + "space %r, expected none" % (space,))
        elif space != want["space"]:
            problems.append(where + "space %r, expected %r" % (space, want["space"]))
    return problems


def run_sltell(sltell, slo):
    result = subprocess.run([sltell, "--json", str(slo)], capture_output=True,
                            text=True, timeout=60)
    if result.returncode != 0:
        raise RuntimeError("sltell exited with %d: %s"
                           % (result.returncode, result.stderr.strip()))
    try:
        return json.loads(result.stdout)
    except json.JSONDecodeError as err:
        raise RuntimeError("sltell printed invalid JSON: %s" % err)


def check(sltell, shaders, sources):
    passed = failed = 0
    files = sorted(Path(sources).glob("*.sl"))
    if not files:
        print("check-params: no .sl files in %s" % sources)
        return 1
    for sl in files:
        label = sl.stem
        try:
            source = parse_shader_source(sl.read_text())
            problems = []
            if source["name"] != sl.stem:
                problems.append("defines shader %r in %s" % (source["name"], sl.name))
            slo = Path(shaders) / (sl.stem + ".slo")
            if not slo.is_file():
                problems.append("%s does not exist" % slo)
            else:
                problems += compare(source, run_sltell(sltell, slo))
        except (SourceError, RuntimeError, OSError, subprocess.TimeoutExpired) as err:
            problems = [str(err)]
        for problem in problems:
            print("%s: %s" % (label, problem))
        if problems:
            failed += 1
        else:
            passed += 1
    print("check-params: %d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


# ------------------------------------------------------------ self-test

SELF_TEST_SOURCES = [
    ("""
/* surface notme() in a comment */
#define KD .5
#include "nothing.h"
float helper(float x) { return surface("Kd", x); }
surface
plastic(float Ka = 1, Kd = .5;      // two on one line
        uniform float roughness = 1/10;
        color specularcolor = 1;
        string texturename = "a \\"b\\".tx";)
{
    Ci = Cs;
}
""", "surface", "plastic", [
        ("Ka", "float", "uniform", False, None, [1.0], None),
        ("Kd", "float", "uniform", False, None, [0.5], None),
        ("roughness", "float", "uniform", False, None, [0.1], None),
        ("specularcolor", "color", "uniform", False, None, [1.0, 1.0, 1.0], None),
        ("texturename", "string", "uniform", False, None, ['a "b".tx'], None),
    ]),
    ("""
light spot(point from = point "shader" (0,0,0), to = point "shader" (0, 0, 1);
           float coneangle = radians(30), conedeltaangle = radians(5);
           output varying float hits = -2 * 3;
           color tint = color "hsv" (.5, 1, 1);
           vector up = (0, 1, -1e-1);
           float angle = PI/2;)
{ }
""", "light", "spot", [
        ("from", "point", "uniform", False, None, [0.0, 0.0, 0.0], "shader"),
        ("to", "point", "uniform", False, None, [0.0, 0.0, 1.0], "shader"),
        ("coneangle", "float", "uniform", False, None, [math.radians(30)], None),
        ("conedeltaangle", "float", "uniform", False, None, [math.radians(5)], None),
        ("hits", "float", "varying", True, None, [-6.0], None),
        ("tint", "color", "uniform", False, None, [0.5, 1.0, 1.0], "hsv"),
        ("up", "vector", "uniform", False, None, [0.0, 1.0, -0.1], None),
        ("angle", "float", "uniform", False, None, [math.pi / 2], None),
    ]),
    ("""
displacement d(float a[3] = {1, 2, 3}; matrix m = 1; matrix z = 0;
               normal n = 2; float k = a[0] * 2; varying point p = P;)
{ }
""", "displacement", "d", [
        ("a", "float", "uniform", False, 3, [1.0, 2.0, 3.0], None),
        ("m", "matrix", "uniform", False, None, IDENTITY, None),
        ("z", "matrix", "uniform", False, None, [0.0] * 16, None),
        ("n", "normal", "uniform", False, None, [2.0, 2.0, 2.0], None),
        ("k", "float", "uniform", False, None, None, None),
        ("p", "point", "varying", False, None, None, None),
    ]),
    ("imager background(color background = 1;) { Oi = 1; }",
     "imager", "background", [
        ("background", "color", "uniform", False, None, [1.0, 1.0, 1.0], None),
    ]),
]


def as_sltell(source):
    """What a correct sltell would print for a parsed source (docs/sltell-json.md)."""
    parameters = [{"name": p["name"], "type": p["type"], "arraylen": p["arraylen"] or 0,
                   "storage": p["storage"], "output": p["output"], "default": p["default"],
                   "space": p["space"] or "", "computed": p["default"] is None}
                  for p in source["parameters"]]
    return {"sheen_object_version": 1, "kind": source["kind"], "name": source["name"],
            "parameters": parameters}


def mutate(param, field):
    """Change one field of a reported parameter; False if it does not apply."""
    if field == "type":
        param["type"] = "float" if param["type"] == "vector" else "vector"
    elif field == "storage":
        param["storage"] = "varying" if param["storage"] == "uniform" else "uniform"
    elif field == "output":
        param["output"] = not param["output"]
    elif field == "arraylen":
        param["arraylen"] += 1
    elif field == "default":
        if param["computed"]:
            param["computed"] = False
        elif param["type"] == "string":
            param["default"][0] += "x"
        else:
            param["default"][-1] += 0.01
    elif param["computed"]:
        return False
    else:
        param["space"] = "object" if param["space"] == "world" else "world"
    return True


def self_test():
    failures = []
    for text, kind, name, expected in SELF_TEST_SOURCES:
        try:
            got = parse_shader_source(text)
        except SourceError as err:
            failures.append("%s: %s" % (name, err))
            continue
        if (got["kind"], got["name"]) != (kind, name):
            failures.append("%s: parsed as %s %s" % (name, got["kind"], got["name"]))
        params = [(p["name"], p["type"], p["storage"], p["output"], p["arraylen"],
                   p["default"], p["space"]) for p in got["parameters"]]
        if len(params) != len(expected):
            failures.append("%s: %d parameters, expected %d" % (name, len(params), len(expected)))
        for have, want in zip(params, expected):
            same = have[:5] == want[:5] and have[6] == want[6] and (
                have[5] == want[5] if want[5] is None or have[5] is None
                else same_default(want[5], have[5], want[1]))
            if not same:
                failures.append("%s: parsed %r, expected %r" % (name, have, want))
        # The comparison must pass on a faithful report and catch each change.
        told = as_sltell(got)
        if compare(got, told):
            failures.append("%s: faithful report rejected: %s" % (name, compare(got, told)))
        for param_index in range(len(told["parameters"])):
            for field in ("type", "storage", "output", "arraylen", "default", "space"):
                mutated = json.loads(json.dumps(told))
                param = mutated["parameters"][param_index]
                if not mutate(param, field):
                    continue
                if not compare(got, mutated):
                    failures.append("%s: changed %s of %s not detected"
                                    % (name, field, param["name"]))
        mutated = json.loads(json.dumps(told))
        first = mutated["parameters"][0]
        if first["type"] != "string" and not first["computed"]:
            first["default"][0] += 1e-7
            if compare(got, mutated):
                failures.append("%s: rounding difference rejected" % name)
        mutated = json.loads(json.dumps(told))
        mutated["parameters"].pop()
        if not compare(got, mutated):
            failures.append("%s: missing parameter not detected" % name)
    for bad in ("surface s(float x;) {}", "surface s(float = 1;) {}",
                "float f() { return 1; }", "surface s(float a[2 = {1,2};) {}"):
        try:
            parse_shader_source(bad)
            failures.append("accepted invalid source %r" % bad)
        except SourceError:
            pass
    for failure in failures:
        print("self-test: " + failure)
    print("check-params self-test: %s" % ("failed" if failures else "passed"))
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sltell", help="the sltell executable")
    parser.add_argument("--shaders", help="folder of compiled .slo files")
    parser.add_argument("--sources", help="folder of the .sl sources")
    parser.add_argument("--self-test", action="store_true",
                        help="check the source parser and the comparison, then exit")
    args = parser.parse_args()
    if args.self_test:
        return self_test()
    if not (args.sltell and args.shaders and args.sources):
        parser.error("--sltell, --shaders and --sources are required")
    return check(args.sltell, args.shaders, args.sources)


if __name__ == "__main__":
    sys.exit(main())
