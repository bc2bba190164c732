// Literal values: numbers, strings, and triples, matrices and arrays written
// with them. Anything computed (radians(30), 2*PI, color "hsv" (...)) is
// evaluated by running its instructions with the interpreter's own kernels
// (lower.cpp), so that the compiler and the runtime can never disagree.
#include "lower.h"

namespace sheen {

namespace {

// A number literal, possibly negated.
bool literal_number(const Expr& e, float& out) {
    if (e.kind == ExprKind::Number) {
        out = float(e.number);
        return true;
    }
    if (e.kind == ExprKind::Unary && e.op == '-' && literal_number(*e.args[0], out)) {
        out = -out;
        return true;
    }
    return false;
}

// The floats of a literal of `type`: a number (widened to every component,
// or to that multiple of the identity for a matrix) or a tuple of numbers.
bool literal_floats(const Expr& e, TypeDesc type, std::vector<float>& out) {
    const Expr* x = &e;
    // A cast of a literal to its own kind of value, with no space: `color 1`, `point (0,0,1)`.
    if (x->kind == ExprKind::Cast && x->text.empty() && x->cast_type.base == type.base) x = x->args[0].get();
    float f;
    if (literal_number(*x, f)) {
        int n = type.components();
        out.assign(size_t(n), type.is_matrix() ? 0.f : f);
        if (type.is_matrix())
            for (int i = 0; i < 4; ++i) out[size_t(i * 5)] = f;
        return n > 0;
    }
    if (x->kind != ExprKind::Tuple || int(x->args.size()) != type.components()) return false;
    out.clear();
    for (auto& a : x->args) {
        if (!literal_number(*a, f)) return false;
        out.push_back(f);
    }
    return true;
}

}  // namespace

bool literal_value(const Expr& e, TypeDesc type, ConstValue& out, std::string* space) {
    out = ConstValue{};
    if (type.is_array()) {
        if (e.kind != ExprKind::Tuple) return false;
        for (auto& a : e.args) {
            ConstValue elem;
            if (!literal_value(*a, type.element(), elem)) return false;
            out.floats.insert(out.floats.end(), elem.floats.begin(), elem.floats.end());
            out.strings.insert(out.strings.end(), elem.strings.begin(), elem.strings.end());
        }
        return true;
    }
    if (type.base == BaseType::String) {
        if (e.kind != ExprKind::String) return false;
        out.strings = {e.text};
        return true;
    }
    // `point "shader" (0,0,1)`: the runtime converts it when it binds the
    // instance, since named spaces belong to the scene.
    if (e.kind == ExprKind::Cast && !e.text.empty() && (type.is_pointlike() || type.is_matrix())) {
        if (!space || !literal_floats(*e.args[0], type, out.floats)) return false;
        *space = e.text;
        return true;
    }
    return literal_floats(e, type, out.floats);
}

}  // namespace sheen
