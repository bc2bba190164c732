// Compile-time evaluation of constant expressions, for parameter defaults
// (so that sltell shows `radians(30)` as 0.523599) and constant operands.
#include "lower.h"

#include "registry.h"

#include <cmath>
#include <functional>
#include <unordered_map>

namespace sheen {

namespace {

using Floats = std::vector<float>;

bool fold_floats(const Expr& e, Floats& out);

// The pure one- and two-argument math builtins, componentwise.
const std::unordered_map<std::string, std::function<float(float)>>& unary_math() {
    static const std::unordered_map<std::string, std::function<float(float)>> table = {
        {"radians", [](float x) { return x * float(M_PI / 180.0); }},
        {"degrees", [](float x) { return x * float(180.0 / M_PI); }},
        {"sin", [](float x) { return std::sin(x); }},
        {"cos", [](float x) { return std::cos(x); }},
        {"tan", [](float x) { return std::tan(x); }},
        {"asin", [](float x) { return std::asin(x); }},
        {"acos", [](float x) { return std::acos(x); }},
        {"atan", [](float x) { return std::atan(x); }},
        {"exp", [](float x) { return std::exp(x); }},
        {"sqrt", [](float x) { return std::sqrt(x); }},
        {"abs", [](float x) { return std::fabs(x); }},
        {"floor", [](float x) { return std::floor(x); }},
        {"ceil", [](float x) { return std::ceil(x); }},
        {"round", [](float x) { return std::round(x); }},
    };
    return table;
}

const std::unordered_map<std::string, std::function<float(float, float)>>& binary_math() {
    static const std::unordered_map<std::string, std::function<float(float, float)>> table = {
        {"pow", [](float x, float y) { return std::pow(x, y); }},
        {"min", [](float x, float y) { return std::min(x, y); }},
        {"max", [](float x, float y) { return std::max(x, y); }},
        {"atan", [](float y, float x) { return std::atan2(y, x); }},
        {"mod", [](float a, float b) { return a - b * std::floor(a / b); }},
    };
    return table;
}

// Broadcasts a float to n components when the other operand has n.
bool widen(Floats& a, size_t n) {
    if (a.size() == n) return true;
    if (a.size() != 1) return false;
    a.assign(n, a[0]);
    return true;
}

bool fold_call(const Expr& e, Floats& out) {
    std::vector<Floats> args(e.args.size());
    for (size_t i = 0; i < e.args.size(); ++i)
        if (!e.args[i]->type.is_float() || !fold_floats(*e.args[i], args[i])) return false;
    if (args.size() == 1) {
        auto it = unary_math().find(e.text);
        if (it == unary_math().end()) return false;
        out = {it->second(args[0][0])};
    } else if (args.size() == 2) {
        auto it = binary_math().find(e.text);
        if (it == binary_math().end()) return false;
        out = {it->second(args[0][0], args[1][0])};
    } else {
        return false;
    }
    return std::isfinite(out[0]);
}

bool fold_floats(const Expr& e, Floats& out) {
    if (e.builtin == nullptr && e.kind == ExprKind::Call) return false;
    switch (e.kind) {
    case ExprKind::Number: out = {float(e.number)}; return true;
    case ExprKind::Name:
        if (e.text == "PI" && !e.var) {
            out = {float(M_PI)};
            return true;
        }
        return false;
    case ExprKind::Unary:
        if (e.op == '!' || !fold_floats(*e.args[0], out)) return false;
        if (e.op == '-')
            for (float& f : out) f = -f;
        return true;
    case ExprKind::Binary: {
        Floats a, b;
        if (!fold_floats(*e.args[0], a) || !fold_floats(*e.args[1], b)) return false;
        if (e.type.is_matrix() || e.args[0]->type.is_matrix() || e.args[1]->type.is_matrix()) return false;
        if (e.binop > BinOp::Div) return false;
        size_t n = std::max(a.size(), b.size());
        if (!widen(a, n) || !widen(b, n)) return false;
        out.resize(n);
        for (size_t i = 0; i < n; ++i) {
            switch (e.binop) {
            case BinOp::Add: out[i] = a[i] + b[i]; break;
            case BinOp::Sub: out[i] = a[i] - b[i]; break;
            case BinOp::Mul: out[i] = a[i] * b[i]; break;
            case BinOp::Div:
                if (b[i] == 0) return false;  // leave division by zero to run time
                out[i] = a[i] / b[i];
                break;
            default: return false;
            }
        }
        return true;
    }
    case ExprKind::Tuple:
        out.clear();
        for (auto& a : e.args) {
            Floats c;
            if (!fold_floats(*a, c) || c.size() != 1) return false;
            out.push_back(c[0]);
        }
        return true;
    case ExprKind::Cast:
        if (!e.text.empty() || !fold_floats(*e.args[0], out)) return false;
        if (e.cast_type.is_matrix()) {
            if (out.size() == 16) return true;
            if (out.size() != 1) return false;
            float x = out[0];
            out.assign(16, 0.f);
            for (int i = 0; i < 4; ++i) out[i * 5] = x;
            return true;
        }
        return widen(out, size_t(e.cast_type.components()));
    case ExprKind::Call: return fold_call(e, out);
    default: return false;
    }
}

// Converts a folded value to the number of components of `type`.
bool shape(Floats& v, TypeDesc type) {
    if (type.is_matrix() && v.size() == 1) {
        float x = v[0];
        v.assign(16, 0.f);
        for (int i = 0; i < 4; ++i) v[i * 5] = x;
        return true;
    }
    return widen(v, size_t(type.components()));
}

}  // namespace

bool fold_constant(const Expr& e, TypeDesc type, ConstValue& out, std::string* space) {
    out = ConstValue{};
    if (type.is_array()) {
        if (e.kind != ExprKind::Tuple) return false;
        for (auto& a : e.args) {
            ConstValue elem;
            if (!fold_constant(*a, type.element(), elem)) return false;
            if (type.base == BaseType::String) {
                out.strings.push_back(elem.strings.at(0));
            } else {
                if (!shape(elem.floats, type.element())) return false;
                out.floats.insert(out.floats.end(), elem.floats.begin(), elem.floats.end());
            }
        }
        return true;
    }
    if (type.is_string()) {
        if (e.kind != ExprKind::String) return false;
        out.strings = {e.text};
        return true;
    }
    // A space-qualified constant (`point "shader" (0,0,1)`) folds when the caller
    // can record the space; the runtime converts it when it binds the instance.
    if (e.kind == ExprKind::Cast && !e.text.empty()) {
        if (!space) return false;
        if (!fold_floats(*e.args[0], out.floats) || !shape(out.floats, type)) return false;
        *space = e.text;
        return true;
    }
    if (!fold_floats(e, out.floats)) return false;
    return shape(out.floats, type);
}

}  // namespace sheen
