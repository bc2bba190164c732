#include "sema.h"

#include "sema_impl.h"

#include "dialect_globals.h"

#include <fmt/format.h>

#include <algorithm>

namespace sheen {

bool assignable(TypeDesc to, TypeDesc from) {
    if (is_error(to) || is_error(from)) return true;
    if (to == from) return true;
    if (to.is_array() || from.is_array()) return false;
    if (from.is_float()) return to.is_triple() || to.is_matrix();
    return to.is_pointlike() && from.is_pointlike();
}

bool whole_array_assignment(TypeDesc to, TypeDesc from) {
    return to.is_array() && from.is_array() && to.base == from.base && (to.is_resizable() || from.is_resizable());
}

bool analyze(TranslationUnit& unit, const BuiltinRegistry& builtins, Diagnostics& diags, Dialect dialect) {
    return Sema(unit, builtins, diags, dialect).run();
}

namespace {

size_t edit_distance(const std::string& a, std::string_view b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

// The default of a parameter declared without one: 0, "", or an array of them.
ExprPtr zero_value(TypeDesc type, SourceLoc loc) {
    auto one = [&] { return std::make_unique<Expr>(type.is_string() ? ExprKind::String : ExprKind::Number, loc); };
    if (!type.is_array()) return one();
    auto list = std::make_unique<Expr>(ExprKind::Tuple, loc);
    for (int i = 0; i < std::max(type.arraylen, 0); ++i) list->args.push_back(one());
    return list;
}

}  // namespace

// A variable promoted to varying in one pass may have been read as uniform
// before the statement that promoted it: the file is checked again, with
// its declaration varying from the start, until nothing more is promoted.
// Each promotion is monotone (uniform to varying), so this ends; messages
// repeated by a later pass are said once (Diagnostics drops repeats).
bool Sema::run() {
    file_shader_ = unit_.shaders.empty() ? nullptr : unit_.shaders[0].get();
    do {
        promoted_ = false;
        for (auto& f : unit_.functions) f->global_uses.clear();
        check_file();
    } while (promoted_ && diags_.error_count() == 0);
    if (unit_.shaders.size() > 1)
        diags_.error(unit_.shaders[1]->loc, fmt::format("a file may define only one shader; '{}' was defined first",
                                                         unit_.shaders[0]->name));
    return diags_.error_count() == 0;
}

void Sema::check_file() {
    push_scope();  // file scope: the file's functions
    size_t next_function = 0;
    auto define_functions_up_to = [&](size_t n) {
        for (; next_function < n && next_function < unit_.file_functions.size(); ++next_function) {
            FunctionDecl* f = unit_.file_functions[next_function];
            declare_function(f);
            check_function(*f);
        }
    };
    for (auto& s : unit_.shaders) {
        define_functions_up_to(s->functions_before);
        check_shader(*s);
    }
    define_functions_up_to(unit_.file_functions.size());
    pop_scope();
}

// ---- scopes ----------------------------------------------------------------

void Sema::declare_var(VarDecl* v) {
    Scope& s = scopes_.back();
    if (auto it = s.vars.find(v->name); it != s.vars.end()) {
        diags_.error(v->loc, fmt::format("'{}' is already declared in this scope", v->name));
        diags_.note(it->second->loc, "the earlier declaration is here");
        return;
    }
    s.vars.emplace(v->name, v);
}

void Sema::declare_function(FunctionDecl* f) {
    auto& same_name = scopes_.back().functions[f->name];
    for (FunctionDecl*& g : same_name) {
        bool same = g->result == f->result && g->formals.size() == f->formals.size();
        for (size_t i = 0; same && i < f->formals.size(); ++i) same = g->formals[i]->type == f->formals[i]->type;
        if (!same) continue;
        // Two libraries that carry the same helper, included together.
        if (dialect_.lenient() && g->tokens == f->tokens) {
            diags_.warning(f->loc, fmt::format("function '{}' is defined again, the same way; the later definition "
                                               "is used (-std=ri32 rejects this)",
                                               f->name));
            diags_.note(g->loc, "the earlier definition is here");
            g = f;
            return;
        }
        diags_.error(f->loc, fmt::format("redefinition of function '{}' with the same formals and result{}", f->name,
                                         dialect_.lenient() ? " but a different body" : ""));
        diags_.note(g->loc, "the earlier definition is here");
        return;
    }
    same_name.push_back(f);
}

VarDecl* Sema::lookup_var(const std::string& name, bool through_barriers) {
    for (size_t i = scopes_.size(); i-- > 0;) {
        if (auto it = scopes_[i].vars.find(name); it != scopes_[i].vars.end()) return it->second;
        if (scopes_[i].barrier && !through_barriers) break;
    }
    return global_var(name);
}

// The predefined variable of that name, if any shader type has one.
VarDecl* Sema::global_var(const std::string& name) {
    if (auto it = globals_.find(name); it != globals_.end()) return it->second;
    const GlobalInfo* info = find_global(ShaderType::Surface, name);
    const DialectGlobal* extra = dialect_.lenient() ? any_dialect_global(name) : nullptr;
    if (!info && !extra) return nullptr;
    auto v = std::make_unique<VarDecl>();
    v->kind = VarKind::Global;
    v->name = name;
    v->type = info ? info->type : extra->type;
    v->storage = info ? info->storage : extra->storage;
    VarDecl* raw = v.get();
    unit_.globals.push_back(std::move(v));
    globals_.emplace(name, raw);
    return raw;
}

std::vector<FunctionDecl*> Sema::lookup_functions(const std::string& name) {
    std::vector<FunctionDecl*> out;
    for (size_t i = scopes_.size(); i-- > 0;)
        if (auto it = scopes_[i].functions.find(name); it != scopes_[i].functions.end())
            out.insert(out.end(), it->second.begin(), it->second.end());
    return out;
}

// A visible name close to `name`, for "did you mean" hints; empty if none.
std::string Sema::suggestion(const std::string& name) {
    std::string best;
    if (name.size() <= 2) return best;  // every short name is close to some other
    // Up to two edits, three for long names: a third of a short name is a
    // different word ("indirect" is not a typo of "incident", nor "rayserver"
    // of "raylevel"), and suggesting it misleads more than it helps.
    size_t best_d = std::max<size_t>(1, std::min<size_t>(name.size() >= 12 ? 3 : 2, (name.size() + 1) / 3));
    auto consider = [&](std::string_view candidate) {
        if (candidate == name) return;
        size_t d = edit_distance(name, candidate);
        // A candidate that the name extends by a few letters ("nondiff" for
        // "nondiffuse") counts as close; "bake" for "bake3d_brdf" does not.
        if (candidate.size() >= 4 && name.size() <= candidate.size() + 3 && name.rfind(candidate, 0) == 0)
            d = std::min(d, size_t(2));
        if (d <= best_d && (best.empty() || d < best_d)) {
            best = std::string(candidate);
            best_d = d;
        }
    };
    for (size_t i = scopes_.size(); i-- > 0;) {
        for (auto& [n, v] : scopes_[i].vars) consider(n);
        for (auto& [n, f] : scopes_[i].functions) consider(n);
    }
    for (std::string_view g : all_global_names())
        if (!shader_ || find_global(shader_->type, g)->access != GlobalAccess::None) consider(g);
    for (const Builtin& b : builtins_.all()) consider(b.name);
    return best;
}

// ---- globals -----------------------------------------------------------------

bool Sema::use_global(VarDecl* g, SourceLoc loc, bool write) {
    if (ctx_.function) {
        // Whether this is allowed depends on the shader that calls the function.
        ctx_.function->global_uses.push_back({g, loc, write, ctx_.lighting == 0});
        if (!write && g->storage == Storage::Varying) ctx_.function->intrinsically_varying = true;
        return true;
    }
    return global_allowed(g, loc, write, ctx_.lighting != 0, SourceLoc{});
}

void Sema::check_global_use(const FunctionDecl::GlobalUse& use, SourceLoc call_loc) {
    if (ctx_.function) {
        // Still inside a function: pass the use up to whoever calls this one.
        ctx_.function->global_uses.push_back({use.var, use.loc, use.write, use.outside_lighting && ctx_.lighting == 0});
        return;
    }
    global_allowed(use.var, use.loc, use.write, !use.outside_lighting || ctx_.lighting != 0, call_loc);
}

bool Sema::global_allowed(VarDecl* g, SourceLoc loc, bool write, bool in_lighting, SourceLoc call_loc) {
    std::string refusal = ri32_refusal(g->name, write, in_lighting);
    if (refusal.empty() || dialect_global_allowed(g, loc, write, refusal)) return true;
    diags_.error(loc, refusal);
    if (call_loc.file >= 0) diags_.note(call_loc, "in the function called here");
    return false;
}

// Why RI 3.2's tables refuse this use of a global in this shader type, or
// "" when they allow it.
std::string Sema::ri32_refusal(const std::string& name, bool write, bool in_lighting) const {
    const GlobalInfo* info = find_global(shader_->type, name);
    const char* kind = shader_type_name(shader_->type);
    if (!info || info->access == GlobalAccess::None)
        return fmt::format("'{}' is not a global variable of {} shaders", name, kind);
    if (info->scope == GlobalScope::IlluminanceBody && !in_lighting)
        return fmt::format("'{}' is available only inside an illuminance statement", name);
    if (info->scope == GlobalScope::LightBody && !in_lighting)
        return fmt::format("'{}' is available only inside an illuminate or solar statement", name);
    if (write && info->access != GlobalAccess::ReadWrite)
        return fmt::format("'{}' is read-only in {} shaders", name, kind);
    return "";
}

// ---- shaders and functions ---------------------------------------------------

void Sema::check_shader(ShaderDecl& s) {
    shader_ = &s;
    ctx_ = Context{};
    push_scope();
    for (auto& p : s.params) {
        if (p->init || is_error(p->type) || dialect_.strict) continue;
        diags_.warning(p->loc, fmt::format("parameter '{}' has no default value: it defaults to {}, as Pixie does "
                                           "(-std=ri32 rejects this)",
                                           p->name, p->type.is_string() ? "\"\"" : "0"));
        p->init = zero_value(p->type, p->loc);
        p->init_is_list = p->type.is_array();
    }
    check_params(s.params);
    for (auto& p : s.params) {
        if (!p->init) diags_.error(p->loc, fmt::format("parameter '{}' needs a default value", p->name));
    }
    check_block(*s.body);
    pop_scope();
    shader_ = nullptr;
}

void Sema::check_params(std::vector<VarDeclPtr>& params) {
    for (auto& p : params) {
        if (find_global(ShaderType::Surface, p->name) && p->kind == VarKind::Param)
            diags_.warning(p->loc, fmt::format("parameter '{}' hides the predefined variable of that name", p->name));
        check_var_decl(*p);
    }
}

void Sema::check_function(FunctionDecl& f) {
    if (f.result.is_array()) diags_.error(f.loc, "a function cannot return an array");
    Context saved = ctx_;
    ctx_ = Context{&f, 0, 0, 0};
    f.checking = true;
    push_scope(true);
    for (auto& formal : f.formals) {
        if (formal->init) diags_.error(formal->init->loc, "function formals cannot have default values");
        declare_var(formal.get());
    }
    check_block(*f.body, false);
    pop_scope();
    f.checking = false;
    f.checked = true;
    if (!f.result.is_void() && !f.has_return)
        diags_.error(f.loc, fmt::format("function '{}' must return a {}", f.name, f.result.name()));
    ctx_ = saved;
}

void Sema::check_var_decl(VarDecl& v) {
    v.varying_depth = ctx_.varying;
    if (v.is_extern) {
        // `extern type name;` names a variable of an enclosing scope (or a global).
        VarDecl* target = lookup_var(v.name, true);
        if (!target) {
            diags_.error(v.loc, fmt::format("extern '{}' does not name a variable of an enclosing scope", v.name));
        } else if (target->type.base != v.type.base || (v.type.arraylen > 0 && target->type != v.type)) {
            diags_.error(v.loc, fmt::format("extern '{}' is declared {} but the variable it names is {}", v.name,
                                            v.type.name(), target->type.name()));
        } else {
            v.extern_target = target->extern_target ? target->extern_target : target;
            v.type = target->type;
            if (!v.storage_written) v.storage = target->storage;
        }
        if (target && target->kind != VarKind::Global) declare_var(&v);
        return;
    }
    if (v.init) check_initializer(v);
    declare_var(&v);
}

void Sema::check_initializer(VarDecl& v) {
    if (v.init_is_list)
        for (auto& a : v.init->args) fold_negated_literal(a, &v);
    else
        fold_negated_literal(v.init, &v);
    Expr& init = *v.init;
    if (v.init_is_list) {
        if (!v.type.is_array()) {
            diags_.error(init.loc, fmt::format("'{}' is not an array; a {{...}} initializer needs one", v.name));
            return;
        }
        if (v.type.arraylen > 0 && int(init.args.size()) != v.type.arraylen)
            diags_.error(init.loc, fmt::format("'{}' has {} elements but its initializer has {}", v.name,
                                               v.type.arraylen, init.args.size()));
        Storage st = Storage::Uniform;
        for (auto& a : init.args) {
            expr(*a, v.type.element());
            require_assignable(v.type.element(), *a, fmt::format("an element of '{}'", v.name));
            if (a->storage == Storage::Varying) st = Storage::Varying;
        }
        init.type = v.type;
        init.storage = st;
        check_store(&v, st, init.loc);
        return;
    }
    expr(init, v.type);
    if (dialect_.lenient() && whole_array_assignment(v.type, init.type)) {
        check_store(&v, init.storage, init.loc);
        return;
    }
    if (v.type.is_array() && !is_error(init.type) && init.type != v.type) {
        diags_.error(init.loc, fmt::format("array '{}' needs a {{...}} initializer", v.name));
        return;
    }
    require_assignable(v.type, init, fmt::format("'{}'", v.name));
    check_store(&v, init.storage, init.loc);
}

// ---- statements --------------------------------------------------------------

void Sema::check_block(Stmt& s, bool new_scope) {
    if (new_scope) push_scope();
    for (auto& st : s.body) {
        if (diags_.too_many_errors()) break;
        check_stmt(*st);
    }
    if (new_scope) pop_scope();
}

void Sema::check_condition(Expr& e, const char* what) {
    TypeDesc t = expr(e, TypeDesc(BaseType::Float));
    if (is_error(t)) return;
    if (!e.is_relation && !t.is_float())
        diags_.error(e.loc, fmt::format("the condition of {} must be a comparison, not a {}", what, t.name()));
    else if (!e.is_relation)
        diags_.warning(e.loc, fmt::format("the condition of {} is a float, not a comparison: non-zero counts as true "
                                          "(an extension of RI 3.2)",
                                          what));
}

void Sema::check_stmt(Stmt& s) {
    switch (s.kind) {
    case StmtKind::Block: check_block(s); return;
    case StmtKind::Empty: return;
    case StmtKind::Expr: expr(*s.expr); return;
    case StmtKind::Decl:
        for (auto& v : s.decls) check_var_decl(*v);
        return;
    case StmtKind::Function:
        declare_function(s.function);
        check_function(*s.function);
        return;
    case StmtKind::If: {
        check_condition(*s.expr, "'if'");
        s.varying = s.expr->storage == Storage::Varying;
        ctx_.varying += s.varying;
        for (auto& b : s.body) {
            push_scope();
            check_stmt(*b);
            pop_scope();
        }
        ctx_.varying -= s.varying;
        return;
    }
    case StmtKind::While: case StmtKind::For: {
        const char* what = s.kind == StmtKind::While ? "'while'" : "'for'";
        if (s.init) expr(*s.init);
        check_condition(*s.expr, what);
        s.varying = s.expr->storage == Storage::Varying;
        ++ctx_.loops;
        ctx_.varying += s.varying;
        push_scope();
        check_stmt(*s.body[0]);
        pop_scope();
        if (s.step) expr(*s.step);
        ctx_.varying -= s.varying;
        --ctx_.loops;
        return;
    }
    case StmtKind::Break: case StmtKind::Continue:
        if (ctx_.loops == 0)
            diags_.error(s.loc, fmt::format("'{}' outside a loop", s.kind == StmtKind::Break ? "break" : "continue"));
        else if (s.count > ctx_.loops)
            diags_.error(s.loc, fmt::format("'{} {}' but only {} loop{} enclose{} it",
                                            s.kind == StmtKind::Break ? "break" : "continue", s.count, ctx_.loops,
                                            ctx_.loops == 1 ? "" : "s", ctx_.loops == 1 ? "s" : ""));
        return;
    case StmtKind::Return: check_return(s); return;
    case StmtKind::Illuminance: case StmtKind::Illuminate: case StmtKind::Solar: case StmtKind::Gather:
        check_lighting_stmt(s);
        return;
    }
}

void Sema::check_return(Stmt& s) {
    FunctionDecl* f = ctx_.function;
    if (!f) {
        diags_.error(s.loc, "'return' outside a function");
        if (s.expr) expr(*s.expr);
        return;
    }
    f->has_return = true;
    if (f->result.is_void()) {
        if (s.expr) {
            expr(*s.expr);
            diags_.error(s.expr->loc, fmt::format("void function '{}' cannot return a value", f->name));
        }
        return;
    }
    if (!s.expr) {
        diags_.error(s.loc, fmt::format("function '{}' must return a {}", f->name, f->result.name()));
        return;
    }
    expr(*s.expr, f->result);
    require_assignable(f->result, *s.expr, fmt::format("the result of '{}'", f->name));
    if (s.expr->storage == Storage::Varying) {
        if (f->result_storage_written && f->result_storage == Storage::Uniform)
            diags_.error(s.expr->loc, fmt::format("function '{}' returns a uniform {} but this value is varying",
                                                  f->name, f->result.name()));
    }
}

// illuminance ([category,] position [, axis, angle] [, "name", value]...) body
// illuminate (position [, axis, angle]) body
// solar ([axis, angle]) body
// gather (category, position, direction, angle, samples, params...) body [else body]
void Sema::check_lighting_stmt(Stmt& s) {
    const char* name = s.kind == StmtKind::Illuminance ? "illuminance"
                       : s.kind == StmtKind::Illuminate ? "illuminate"
                       : s.kind == StmtKind::Solar ? "solar"
                                                    : "gather";
    bool in_light_shader = shader_ && shader_->type == ShaderType::Light;
    // 3Delight's light shaders gather too: from an environment map
    // ("environment:MAP"), with solar or illuminate inside to send its light
    // (docs/dialect.md, class 1). There the body is the light's own code.
    bool light_gather = s.kind == StmtKind::Gather && in_light_shader && dialect_.lenient();
    if (shader_ || !ctx_.function) {
        bool ok = s.kind == StmtKind::Illuminance || s.kind == StmtKind::Gather ? !in_light_shader : in_light_shader;
        if (light_gather) ok = true;
        if (!ok)
            diags_.error(s.loc, fmt::format("'{}' is not allowed in {} shaders", name,
                                            shader_type_name(shader_ ? shader_->type : ShaderType::Surface)));
    }
    if (ctx_.lighting && s.kind != StmtKind::Gather)
        diags_.error(s.loc, fmt::format("'{}' cannot be nested inside another lighting statement", name));

    std::vector<TypeDesc> want;  // the argument types of the form used
    size_t first = 0;            // 1 when illuminance starts with a category
    std::vector<TypeDesc> types;
    for (auto& a : s.args) types.push_back(expr(*a));
    if (s.kind == StmtKind::Illuminance) take_illuminance_options(s, types);
    auto is_str = [&](size_t i) { return i < types.size() && types[i].is_string(); };
    const TypeDesc P(BaseType::Point), V(BaseType::Vector), F(BaseType::Float), S(BaseType::String);
    switch (s.kind) {
    case StmtKind::Illuminance:
        first = is_str(0) ? 1 : 0;
        if (s.args.size() - first == 1) want = {P};
        else if (s.args.size() - first == 3) want = {P, V, F};
        break;
    case StmtKind::Illuminate:
        if (s.args.size() == 1) want = {P};
        else if (s.args.size() == 3) want = {P, V, F};
        break;
    case StmtKind::Solar:
        if (s.args.empty()) want = {};
        else if (s.args.size() == 2) want = {V, F};
        break;
    case StmtKind::Gather:
        // gather(category, P, dir, angle, samples, "name", value...)
        if (s.args.size() >= 5 && (s.args.size() - 5) % 2 == 0) want = {S, P, V, F, F};
        break;
    default: break;
    }
    bool arity_ok = (s.kind == StmtKind::Solar && s.args.empty()) || !want.empty();
    if (!arity_ok) {
        // The dialect's illuminance takes PRMan 13's option list (take_illuminance_options).
        const char* forms[] = {dialect_.lenient()
                                   ? "illuminance([category,] position [, axis, angle] [, \"name\", value]...)"
                                   : "illuminance([category,] position [, axis, angle])",
                               "illuminate(position [, axis, angle])", "solar([axis, angle])",
                               "gather(category, position, direction, angle, samples [, \"name\", value]...)"};
        int k = s.kind == StmtKind::Illuminance ? 0 : s.kind == StmtKind::Illuminate ? 1 : s.kind == StmtKind::Solar ? 2 : 3;
        diags_.error(s.loc, fmt::format("wrong number of arguments to '{}': expected {}", name, forms[k]));
    } else {
        for (size_t i = 0; i < want.size(); ++i) {
            Expr& a = *s.args[first + i];
            if (!assignable(want[i], a.type) || (want[i].is_string() != a.type.is_string()))
                diags_.error(a.loc, fmt::format("argument {} of '{}' must be a {}, not a {}", first + i + 1, name,
                                                want[i].name(), a.type.name()));
        }
        for (size_t i = want.size(); s.kind == StmtKind::Gather && i < s.args.size(); i += 2)
            if (!types[i].is_string())
                diags_.error(s.args[i]->loc, "gather options are \"name\", value pairs");
    }
    int saved = ctx_.lighting;
    ctx_.lighting = light_gather ? saved : s.kind == StmtKind::Illuminance || s.kind == StmtKind::Gather ? 1 : 2;
    // The body runs for the points each light reaches: a varying context.
    ++ctx_.varying;
    for (size_t i = 0; i < s.body.size(); ++i) {
        if (i == 1) ctx_.lighting = saved;  // the else branch of gather runs without light variables
        push_scope();
        check_stmt(*s.body[i]);
        pop_scope();
    }
    --ctx_.varying;
    ctx_.lighting = saved;
    if (ctx_.function && s.kind != StmtKind::Gather) ctx_.function->intrinsically_varying = true;
}

}  // namespace sheen
