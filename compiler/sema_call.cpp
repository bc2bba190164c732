// Calls: user functions and builtins, overload resolution by argument
// types and by the type the context asks for (return-type polymorphism).
#include "sema_impl.h"

#include "bind_args.h"

#include <fmt/format.h>

#include <limits>
#include <utility>

namespace sheen {

namespace {

constexpr int kNoMatch = std::numeric_limits<int>::max();

// The first argument of these may be `name[channel]`.
bool takes_channel(const std::string& name) {
    return name == "texture" || name == "environment" || name == "shadow" || name == "bump";
}

bool is_bare_triple(const Expr& e) { return e.kind == ExprKind::Tuple && e.args.size() == 3; }

// The cost of passing `arg` where `param` is wanted; kNoMatch if it cannot be.
int conversion_cost(const Expr& arg, TypeDesc param) {
    TypeDesc a = arg.type;
    if (is_error(a)) return 0;
    if (param.is_array() || a.is_array()) {
        if (a.base != param.base || !a.is_array() || !param.is_array()) return kNoMatch;
        return param.arraylen < 0 || param.arraylen == a.arraylen ? 0 : kNoMatch;
    }
    if (a == param) return 0;
    if (is_bare_triple(arg) && param.is_triple()) return 0;
    if (a.is_float() && (param.is_triple() || param.is_matrix())) return 2;
    if (a.is_pointlike() && param.is_pointlike()) return 1;
    return kNoMatch;
}

// How well a result type suits what the context wants: an exact type first,
// then one that converts; with no wish, float first (as PRMan and Aqsis do).
int result_cost(TypeDesc result, TypeDesc expected) {
    if (expected.is_void() || is_error(expected)) return result.is_float() ? 0 : result.is_void() ? 0 : 1;
    if (result == expected) return 0;
    if (result.is_pointlike() && expected.is_pointlike()) return 1;
    if (result.is_float() && (expected.is_triple() || expected.is_matrix())) return 2;
    return 3;
}

std::string arg_types(const Expr& call) {
    std::string s;
    for (auto& a : call.args) s += (s.empty() ? "" : ", ") + (is_error(a->type) ? std::string("?") : a->type.name());
    return s;
}

}  // namespace

bool Sema::names_an_array(const Expr& e) {
    if (e.kind != ExprKind::Name) return false;
    const VarDecl* v = lookup_var(e.text);
    return v && v->type.is_array();
}

TypeDesc Sema::call_expr(Expr& e, TypeDesc expected) {
    bool channel = false;
    for (size_t i = 0; i < e.args.size(); ++i) {
        Expr& a = *e.args[i];
        if (i == 0 && takes_channel(e.text) && a.kind == ExprKind::Index && !names_an_array(*a.args[0])) {
            // "map.tx"[ch]: the index selects the first channel; the type is the name's
            // (of an array of names, names[i] is an element, and names[i][ch] its channel).
            TypeDesc nt = expr(*a.args[0]);
            TypeDesc ct = expr(*a.args[1], TypeDesc(BaseType::Float));
            if (!is_error(ct) && !ct.is_float()) diags_.error(a.args[1]->loc, "a texture channel must be a float");
            a.type = nt;
            a.storage = a.args[0]->storage;
            channel = true;
            continue;
        }
        expr(a);
    }
    for (auto& a : e.args)
        if (is_error(a->type)) return kErrorType;
    if (dialect_.lenient() && e.text == "shadow") drop_soft_shadow_source(e);

    std::vector<FunctionDecl*> user = lookup_functions(e.text);
    if (user.empty()) {
        rename_foreign_function(e);
        rayserver_as_builtin(e);
    }
    const Builtin* builtin = builtins_.find(e.text);
    const Builtin* hidden_by_strict = nullptr;
    if (builtin && dialect_.strict && (builtin->signatures.at(0).flags & kDialectOnly))
        hidden_by_strict = std::exchange(builtin, nullptr);
    if (!user.empty() && !channel) {
        TypeDesc t = call_user(e, user, expected);
        if (e.function || !builtin) return t;
    }
    if (builtin) return call_builtin(e, *builtin, expected);
    if (user.empty()) {
        std::string hint = hidden_by_strict ? std::string() : suggestion(e.text);
        if (hidden_by_strict)
            diags_.error(e.loc, fmt::format("unknown function '{}' in RI 3.2: it is one of the functions of later "
                                            "renderers that the production dialect declares (docs/dialect.md, "
                                            "class 1), and -std=ri32 does not",
                                            e.text));
        else if (!hint.empty()) diags_.error(e.loc, fmt::format("unknown function '{}'; did you mean '{}'?", e.text, hint));
        else if (builtins_.plugin_search().empty()) diags_.error(e.loc, fmt::format("unknown function '{}'", e.text));
        else
            diags_.error(e.loc, fmt::format("unknown function '{}': no built-in, and no plugin shadeop on the search "
                                            "path exports it (searched: {})",
                                            e.text, builtins_.plugin_search()));
    }
    return kErrorType;
}

TypeDesc Sema::call_user(Expr& e, std::vector<FunctionDecl*>& candidates, TypeDesc expected) {
    FunctionDecl* best = nullptr;
    int best_cost = kNoMatch;
    for (FunctionDecl* f : candidates) {
        if (f->formals.size() != e.args.size()) continue;
        int cost = 0;
        for (size_t i = 0; i < e.args.size() && cost != kNoMatch; ++i) {
            int c = conversion_cost(*e.args[i], f->formals[i]->type);
            // By reference: an output formal takes exactly its type.
            if (f->formals[i]->output && c != 0) c = kNoMatch;
            cost = c == kNoMatch ? kNoMatch : cost + 10 * c;
        }
        if (cost == kNoMatch) continue;
        cost += result_cost(f->result, expected);
        if (cost < best_cost) best = f, best_cost = cost;
    }
    if (!best) {
        if (builtins_.find(e.text)) return kErrorType;  // the builtin of that name may fit
        std::vector<std::string> protos;
        for (FunctionDecl* f : candidates) {
            std::string p = f->result.name() + " " + f->name + "(";
            for (size_t i = 0; i < f->formals.size(); ++i)
                p += (i ? ", " : "") + std::string(f->formals[i]->output ? "output " : "") + f->formals[i]->type.name();
            protos.push_back(p + ")");
        }
        report_no_match(e, protos);
        return kErrorType;
    }
    if (best->checking) {
        diags_.error(e.loc, fmt::format("'{}' calls itself; the shading language has no recursion", e.text));
        return kErrorType;
    }
    e.function = best;
    if (!best->called) {
        best->called = true;
        for (const FunctionDecl::Warning& w : best->promotion_warnings) diags_.warning(w.loc, w.text);
        best->promotion_warnings.clear();
    }
    Storage st = best->intrinsically_varying || (best->result_storage_written && best->result_storage == Storage::Varying)
                     ? Storage::Varying
                     : Storage::Uniform;
    for (size_t i = 0; i < e.args.size(); ++i) {
        VarDecl& formal = *best->formals[i];
        Expr& arg = *e.args[i];
        if (is_bare_triple(arg)) arg.type = formal.type;
        if (formal.storage_written && formal.storage == Storage::Uniform && arg.storage == Storage::Varying) {
            // The formal aliases its argument once inlined: in this call it is
            // varying, and so is what the body computes from it.
            if (dialect_.lenient())
                diags_.warning(arg.loc, fmt::format("argument {} of '{}' is varying but formal '{}' is declared "
                                                    "uniform: it is varying in this call (-std=ri32 rejects this)",
                                                    i + 1, e.text, formal.name));
            else
                diags_.error(arg.loc, fmt::format("argument {} of '{}' is varying but formal '{}' is uniform", i + 1,
                                                  e.text, formal.name));
        }
        if (!formal.output && arg.storage == Storage::Varying) st = Storage::Varying;
    }
    for (size_t i = 0; i < e.args.size(); ++i) {
        const VarDecl& formal = *best->formals[i];
        if (!formal.output) continue;
        // An output formal declared uniform that the body assigns only
        // uniform values, under no condition that may be varying, leaves a
        // uniform value, whatever else the body does.
        bool uniform_formal = formal.storage_written && formal.storage == Storage::Uniform && !formal.promoted &&
                              !formal.assigned_under_varying;
        if (VarDecl* v = check_lvalue(*e.args[i], "pass as an output argument"))
            check_store(v, uniform_formal ? Storage::Uniform : st, e.args[i]->loc);
    }
    for (const FunctionDecl::GlobalUse& use : best->global_uses) check_global_use(use, e.loc);
    if (ctx_.function && best->intrinsically_varying) ctx_.function->intrinsically_varying = true;
    e.storage = st;
    return best->result;
}

// PRMan 3.8's soft shadows (Application Note #26): shadow("a,b,...", P,
// "source", P1, P2, P3, P4, ...) takes the corners of an area light after
// "source". Without soft shadows the lookup is the ordinary one at P, as
// from a point light: the corners are dropped, with a warning, and the
// other options stay.
void Sema::drop_soft_shadow_source(Expr& e) {
    for (size_t k = 2; k + 4 < e.args.size(); k += 2) {
        const Expr& key = *e.args[k];
        if (key.kind != ExprKind::String || key.text != "source") continue;
        bool corners = true;
        for (size_t c = k + 1; c <= k + 4; ++c) corners = corners && e.args[c]->type.is_pointlike();
        if (!corners) return;
        diags_.warning(key.loc, "soft shadows from an area light's corners (\"source\", PRMan 3.8) are not supported: "
                                "the shadow is looked up at the point, as from a point light (-std=ri32 rejects this)");
        e.args.erase(e.args.begin() + std::ptrdiff_t(k), e.args.begin() + std::ptrdiff_t(k + 5));
        return;
    }
}

TypeDesc Sema::call_builtin(Expr& e, const Builtin& b, TypeDesc expected) {
    const BuiltinSignature* best = nullptr;
    int best_cost = kNoMatch;
    // -std=ri32 knows only RI 3.2's signatures of a function the dialect extends.
    auto known = [&](const BuiltinSignature& sig) { return !(dialect_.strict && (sig.flags & kDialectOnly)); };
    for (const BuiltinSignature& sig : b.signatures) {
        if (!known(sig)) continue;
        int cost = 0;
        size_t i = 0;
        for (const BuiltinParam& p : sig.params) {
            if (cost == kNoMatch) break;
            switch (p.kind) {
            case ParamKind::Single: {
                if (i >= e.args.size()) {
                    cost = kNoMatch;
                    break;
                }
                int c = conversion_cost(*e.args[i], p.type);
                if (p.output && c != 0 && !(p.type.is_pointlike() && e.args[i]->type.is_pointlike())) c = kNoMatch;
                cost = c == kNoMatch ? kNoMatch : cost + 10 * c;
                ++i;
                break;
            }
            case ParamKind::AnyType:
                if (i >= e.args.size()) cost = kNoMatch;
                ++i;
                break;
            case ParamKind::Repeated:
                for (; i < e.args.size() && cost != kNoMatch; ++i) {
                    int c = conversion_cost(*e.args[i], p.type);
                    cost = c == kNoMatch ? kNoMatch : cost + 10 * c;
                }
                break;
            case ParamKind::OptionPairs:
                if ((e.args.size() - i) % 2 != 0) cost = kNoMatch;
                for (size_t k = i; k < e.args.size() && cost != kNoMatch; k += 2)
                    if (!e.args[k]->type.is_string()) cost = kNoMatch;
                i = e.args.size();
                break;
            case ParamKind::FormatArgs: i = e.args.size(); break;
            }
        }
        if (cost == kNoMatch || i != e.args.size()) continue;
        cost += result_cost(sig.result, expected);
        if (cost < best_cost) best = &sig, best_cost = cost;
    }
    if (!best) {
        std::vector<std::string> protos;
        for (const BuiltinSignature& sig : b.signatures)
            if (known(sig)) protos.push_back(sig.prototype);
        report_no_match(e, protos);
        return kErrorType;
    }
    e.builtin = best;
    if ((best->flags & kIlluminanceOnly) && ctx_.lighting != 1 && !ctx_.function)
        diags_.error(e.loc, fmt::format("'{}' can be called only inside an illuminance statement", e.text));

    Storage st = best->flags & kAlwaysVarying ? Storage::Varying : Storage::Uniform;
    std::vector<const BuiltinParam*> param_of = bind_arguments(*best, e.args.size());
    mark_written_pair_values(e, param_of);
    auto written = [&](size_t k) {
        const BuiltinParam* p = param_of[k];
        return p && p->output && (p->kind != ParamKind::OptionPairs || e.args[k]->written_by_call);
    };
    for (size_t k = 0; k < e.args.size(); ++k) {
        const BuiltinParam* p = param_of[k];
        Expr& arg = *e.args[k];
        if (p && p->kind == ParamKind::Single && is_bare_triple(arg)) arg.type = p->type;
        if (p && p->name.ends_with("space") && arg.kind == ExprKind::String && e.text != "ctransform")
            rename_eye_space(arg.text);  // a coordinate system's name (ctransform's are colour spaces)
        if (p && p->uniform_only && arg.storage == Storage::Varying) {
            // An output's uniform answer can fill a varying variable: each point gets it.
            if (p->output && dialect_.lenient())
                warn_dialect_once(e.text + ":varying-output", arg.loc,
                                  fmt::format("'{}' gives one answer for the grid: every point of the varying "
                                              "variable gets it",
                                              e.text));
            else
                diags_.error(arg.loc, fmt::format("argument {} of '{}' ({}) must be uniform", k + 1, e.text, p->name));
        }
        if (!written(k) && arg.storage == Storage::Varying && !(best->flags & kUniformResult)) st = Storage::Varying;
    }
    for (size_t k = 0; k < e.args.size(); ++k) {
        const BuiltinParam* p = param_of[k];
        if (!written(k)) continue;
        VarDecl* v = check_lvalue(*e.args[k], "pass as an output argument");
        // Message passing converts what it can at run time (and returns 0 otherwise).
        if (v && p->kind != ParamKind::AnyType) check_store(v, st, e.args[k]->loc);
    }
    if (ctx_.function && st == Storage::Varying && (best->flags & kAlwaysVarying))
        ctx_.function->intrinsically_varying = true;
    e.storage = st;
    return best->result;
}

// In an `output params...` list (texture3d), the values that are variables
// the shader may write are the call's outputs; a value that is an
// expression or a read-only parameter is an input (an option's value).
void Sema::mark_written_pair_values(Expr& e, const std::vector<const BuiltinParam*>& param_of) {
    size_t k = 0;
    while (k < param_of.size() && !(param_of[k] && param_of[k]->output && param_of[k]->kind == ParamKind::OptionPairs))
        ++k;
    for (size_t v = k + 1; v < e.args.size(); v += 2) {
        Expr* base = e.args[v]->kind == ExprKind::Index ? e.args[v]->args[0].get() : e.args[v].get();
        if (base->kind != ExprKind::Name || !base->var) continue;
        const VarDecl* target = base->var->extern_target ? base->var->extern_target : base->var;
        bool read_only = (target->kind == VarKind::Param || target->kind == VarKind::FunctionFormal) && !target->output;
        e.args[v]->written_by_call = !read_only;
    }
}

void Sema::report_no_match(Expr& e, const std::vector<std::string>& prototypes) {
    diags_.error(e.loc, fmt::format("no matching function for call to '{}({})'", e.text, arg_types(e)));
    size_t shown = 0;
    for (const std::string& p : prototypes) {
        if (++shown > 12) {
            diags_.note(SourceLoc{}, fmt::format("and {} more candidates", prototypes.size() - 12));
            break;
        }
        diags_.note(SourceLoc{}, "candidate: " + p);
    }
}

}  // namespace sheen
