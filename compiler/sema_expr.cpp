// Expressions: types, storage classes and lvalues.
#include "sema_impl.h"

#include <fmt/format.h>

#include <set>

namespace sheen {

namespace {

// The storage of a value computed from these operands.
Storage join(Storage a, Storage b) { return a == Storage::Varying || b == Storage::Varying ? Storage::Varying : Storage::Uniform; }

// The point-like result of mixing two point-like operands of + - * /:
// point op vector is a point, point - point a vector, normal op normal a normal.
TypeDesc pointlike_result(BinOp op, TypeDesc a, TypeDesc b) {
    if (a == b) return op == BinOp::Sub && a.base == BaseType::Point ? TypeDesc(BaseType::Vector) : a;
    if (a.base == BaseType::Point || b.base == BaseType::Point) return TypeDesc(BaseType::Point);
    return TypeDesc(BaseType::Vector);
}

}  // namespace

TypeDesc Sema::expr(Expr& e, TypeDesc expected) {
    TypeDesc t;
    switch (e.kind) {
    case ExprKind::Number: t = TypeDesc(BaseType::Float); break;
    case ExprKind::String: t = TypeDesc(BaseType::String); break;
    case ExprKind::Name: t = name_expr(e); break;
    case ExprKind::Unary: t = unary_expr(e, expected); break;
    case ExprKind::Binary: t = binary_expr(e, expected); break;
    case ExprKind::Assign: t = assign_expr(e); break;
    case ExprKind::Ternary: t = ternary_expr(e, expected); break;
    case ExprKind::Call: t = call_expr(e, expected); break;
    case ExprKind::Index: t = index_expr(e); break;
    case ExprKind::Cast: t = cast_expr(e); break;
    case ExprKind::Tuple: t = tuple_expr(e, expected); break;
    }
    e.type = t;
    return t;
}

TypeDesc Sema::name_expr(Expr& e) {
    if (e.text == "PI" && !lookup_var("PI")) {
        e.storage = Storage::Uniform;
        return TypeDesc(BaseType::Float);
    }
    VarDecl* v = lookup_var(e.text);
    if (!v) {
        if (lookup_var(e.text, true))
            diags_.error(e.loc, fmt::format("'{}' belongs to an enclosing scope; declare it 'extern {} {};' to use it "
                                            "inside this function",
                                            e.text, lookup_var(e.text, true)->type.element().name(), e.text));
        else if (std::string hint = suggestion(e.text); !hint.empty())
            diags_.error(e.loc, fmt::format("undeclared identifier '{}'; did you mean '{}'?", e.text, hint));
        else
            diags_.error(e.loc, fmt::format("undeclared identifier '{}'", e.text));
        // Declare it quietly so that later uses do not repeat the message.
        auto dummy = std::make_unique<VarDecl>();
        dummy->name = e.text;
        dummy->type = kErrorType;
        dummy->loc = e.loc;
        scopes_.back().vars.emplace(e.text, dummy.get());
        unit_.globals.push_back(std::move(dummy));
        return kErrorType;
    }
    VarDecl* target = v->extern_target ? v->extern_target : v;
    if (TypeDesc zero; target->kind == VarKind::Global && dialect_light_outside_illuminance(e, target, zero))
        return zero;
    if (TypeDesc aliased; target->kind == VarKind::Global && dialect_global_alias(e, aliased)) return aliased;
    e.var = v;
    e.storage = v->storage;
    if (target->kind == VarKind::Global && assigning_op_ != '=') use_global(target, e.loc, false);  // a read
    else if (ctx_.function && v->is_extern && v->storage == Storage::Varying) ctx_.function->intrinsically_varying = true;
    return v->type;
}

TypeDesc Sema::unary_expr(Expr& e, TypeDesc expected) {
    Expr& a = *e.args[0];
    TypeDesc t = expr(a, e.op == '!' ? TypeDesc() : expected);
    e.storage = a.storage;
    if (is_error(t)) return t;
    if (e.op == '!') {
        if (!a.is_relation && !t.is_float()) {
            diags_.error(e.loc, fmt::format("'!' needs a comparison, not a {}", t.name()));
            return kErrorType;
        }
        e.is_relation = true;
        return TypeDesc(BaseType::Float);
    }
    if (!(t.is_float() || t.is_triple() || t.is_matrix())) {
        diags_.error(e.loc, fmt::format("unary '{}' cannot apply to a {}", e.op, t.name()));
        return kErrorType;
    }
    return t;
}

TypeDesc Sema::binary_expr(Expr& e, TypeDesc expected) {
    // Arithmetic passes the type that the context wants to its operands, so
    // that `Ci = Cs * texture(name)` reads a color texture.
    bool arithmetic = e.binop == BinOp::Add || e.binop == BinOp::Sub || e.binop == BinOp::Mul || e.binop == BinOp::Div;
    TypeDesc want = arithmetic && !expected.is_matrix() ? expected : TypeDesc();
    if (e.binop == BinOp::Dot || e.binop == BinOp::Cross) want = TypeDesc(BaseType::Vector);
    TypeDesc a = expr(*e.args[0], want);
    TypeDesc b = expr(*e.args[1], want);
    e.storage = join(e.args[0]->storage, e.args[1]->storage);
    if (is_error(a) || is_error(b)) return kErrorType;
    TypeDesc r = binary_result(e, a, b);
    if (arithmetic && (e.args[0]->is_relation || e.args[1]->is_relation))
        diags_.warning(e.loc, "a comparison used as a float (1 or 0) is an extension of RI 3.2");
    if (is_error(r))
        diags_.error(e.loc, fmt::format("operator '{}' cannot combine a {} and a {}", binop_spelling(e.binop), a.name(),
                                        b.name()));
    return r;
}

TypeDesc Sema::binary_result(Expr& e, TypeDesc a, TypeDesc b) {
    if (a.is_array() || b.is_array()) return kErrorType;
    const TypeDesc F(BaseType::Float);
    switch (e.binop) {
    case BinOp::And: case BinOp::Or:
        e.is_relation = true;
        if ((!e.args[0]->is_relation && !a.is_float()) || (!e.args[1]->is_relation && !b.is_float())) return kErrorType;
        return F;
    case BinOp::Lt: case BinOp::Le: case BinOp::Gt: case BinOp::Ge:
        e.is_relation = true;
        return a.is_float() && b.is_float() ? F : kErrorType;
    case BinOp::Eq: case BinOp::Ne:
        e.is_relation = true;
        if (a.is_string() || b.is_string()) return a == b ? F : kErrorType;
        if (a == b || (a.is_pointlike() && b.is_pointlike())) return F;
        if (a.is_float() && (b.is_triple() || b.is_matrix())) return F;
        if (b.is_float() && (a.is_triple() || a.is_matrix())) return F;
        return kErrorType;
    case BinOp::Dot:
        if (a.is_pointlike() && b.is_pointlike()) return F;
        if (a.is_color() && b.is_color()) return F;
        return kErrorType;
    case BinOp::Cross:
        if (a.is_pointlike() && b.is_pointlike()) return a == b ? a : TypeDesc(BaseType::Vector);
        return kErrorType;
    case BinOp::Add: case BinOp::Sub: case BinOp::Mul: case BinOp::Div: break;
    }
    if (a.is_string() || b.is_string()) return kErrorType;
    if (a.is_float() && b.is_float()) return F;
    if (a.is_matrix() || b.is_matrix()) {
        // m*m, m/m (times the inverse), and a float scaling a matrix; + and - of
        // two matrices are an extension (Pixie's addmm/submm).
        if (a.is_matrix() && b.is_matrix()) return a;
        bool scale = (e.binop == BinOp::Mul) || (e.binop == BinOp::Div);
        if (scale && (a.is_float() || b.is_float())) return TypeDesc(BaseType::Matrix);
        return kErrorType;
    }
    if (a.is_float()) return b;
    if (b.is_float()) return a;
    if (a.is_color() || b.is_color()) return a == b ? a : kErrorType;
    return pointlike_result(e.binop, a, b);
}

TypeDesc Sema::assign_expr(Expr& e) {
    Expr& lhs = *e.args[0];
    assigning_op_ = lhs.kind == ExprKind::Name ? e.op : 0;
    TypeDesc lt = expr(lhs);
    assigning_op_ = 0;
    VarDecl* target = check_lvalue(lhs, "assign to");
    if (e.op == '=') fold_negated_literal(e.args[1], target);
    Expr& rhs = *e.args[1];
    TypeDesc rt = expr(rhs, lt);
    e.storage = rhs.storage;
    if (is_error(lt) || is_error(rt)) return kErrorType;
    if (e.op == '=' && lhs.kind != ExprKind::Index && dialect_.lenient() && whole_array_assignment(lt, rt)) {
        if (target) check_store(target, rhs.storage, e.loc);
        e.storage = join(e.storage, lhs.storage);
        return lt;
    }
    if (lt.is_array() && lhs.kind != ExprKind::Index) {
        diags_.error(e.loc, fmt::format("cannot assign whole arrays ('{}'); assign elements one at a time", lhs.text));
        return kErrorType;
    }
    if (e.op != '=') {
        Expr probe(ExprKind::Binary, e.loc);
        probe.binop = e.op == '+' ? BinOp::Add : e.op == '-' ? BinOp::Sub : e.op == '*' ? BinOp::Mul : BinOp::Div;
        probe.args.push_back(std::make_unique<Expr>(ExprKind::Number, e.loc));
        probe.args.push_back(std::make_unique<Expr>(ExprKind::Number, e.loc));
        TypeDesc r = binary_result(probe, lt, rt);
        if (is_error(r) || !assignable(lt, r)) {
            diags_.error(e.loc, fmt::format("operator '{}=' cannot combine a {} and a {}", e.op, lt.name(), rt.name()));
            return kErrorType;
        }
    } else {
        require_assignable(lt, rhs, lhs.kind == ExprKind::Name ? fmt::format("'{}'", lhs.text) : "an array element");
    }
    if (target) {
        Storage st = rhs.storage;
        if (lhs.kind == ExprKind::Index) st = join(st, lhs.args[1]->storage);
        check_store(target, st, e.loc);
    }
    e.storage = join(e.storage, lhs.storage);
    return lt;
}

// `-2` is an operation on the constant 2, and lowered so its result is a
// temporary; under a varying condition a temporary is varying, so a uniform
// variable could take `2.5` there but not `-2`. Where that would be
// rejected (a uniform target under a varying condition), the negation is
// folded into the literal. Elsewhere the tree is left alone, so that code
// which compiled before is unchanged.
void Sema::fold_negated_literal(ExprPtr& value, const VarDecl* target) {
    if (!target || !value || ctx_.varying == 0) return;
    const VarDecl* t = target->extern_target ? target->extern_target : target;
    if (t->storage != Storage::Uniform) return;
    Expr& e = *value;
    if (e.kind != ExprKind::Unary || e.op != '-' || e.args[0]->kind != ExprKind::Number) return;
    auto folded = std::make_unique<Expr>(ExprKind::Number, e.loc);
    folded->number = -e.args[0]->number;
    value = std::move(folded);
}

void Sema::require_assignable(TypeDesc to, Expr& from, const std::string& what) {
    if (is_error(to) || is_error(from.type)) return;
    if (from.is_relation) {
        if (to.is_float())
            diags_.warning(from.loc, "a comparison used as a float (1 or 0) is an extension of RI 3.2");
        else
            diags_.error(from.loc, fmt::format("a comparison cannot be used as a {}", to.name()));
        return;
    }
    if (assignable(to, from.type)) return;
    // `Ci = vector noise(P)`, `point p = Cs`: Aqsis converts any triple to
    // any other (its cast table, libs/slcomp/parse/parsenode.cpp), and its
    // tests do this; the three components are copied as they are.
    if (dialect_.lenient() && to.is_triple() && from.type.is_triple() && !to.is_array() && !from.type.is_array()) {
        diags_.warning(from.loc, fmt::format("a {} assigned to {}, which is a {}: its three components are copied, as "
                                             "Aqsis does; RI 3.2 keeps colors and points apart (-std=ri32 rejects this)",
                                             from.type.name(), what, to.name()));
        return;
    }
    diags_.error(from.loc, fmt::format("cannot assign a {} to {}, which is a {}", from.type.name(), what, to.name()));
}

// Storing a value of storage `st` into `target`: a varying value cannot go
// into a uniform variable, nor any value under a varying condition that the
// variable's declaration is outside of.
void Sema::check_store(VarDecl* v, Storage st, SourceLoc loc) {
    if (is_error(v->type) || v->storage != Storage::Uniform) return;
    if (st == Storage::Varying) {
        if (v->kind == VarKind::Param && v->output && !v->storage_written) {
            // Compilers of the RI 3.2 era inferred this; accept it likewise.
            diags_.warning(loc, fmt::format("output parameter '{}' has no storage class and is assigned a varying "
                                            "value: it is made varying",
                                            v->name));
            v->storage = Storage::Varying;
            return;
        }
        if (promote(v, loc, "it is assigned a varying value")) return;
        // In a function, a value is varying here when it comes from a formal
        // without a storage class, which has the storage of its argument: a
        // uniform global it is stored into (an imager's alpha, set by a
        // helper as SiTex's shaders in Aqsis's distribution do) is checked
        // in each inlined copy instead, by the lowering, with the arguments
        // of that call.
        if (dialect_.lenient() && ctx_.function && (v->is_extern || v->kind == VarKind::Global)) return;
        if (v->kind == VarKind::Param && dialect_.lenient())
            diags_.error(loc, fmt::format("cannot assign a varying value to uniform parameter '{}': a parameter's "
                                          "storage class is part of the shader's interface, so it is not made "
                                          "varying for you; declare it varying",
                                          v->name));
        else
            diags_.error(loc, fmt::format("cannot assign a varying value to uniform {} '{}'",
                                          v->kind == VarKind::Param ? "parameter" : "variable", v->name));
        return;
    }
    if (ctx_.varying > v->varying_depth && v->kind == VarKind::FunctionFormal && ctx_.function) {
        // Whether the condition is varying depends on the call's arguments:
        // the call decides (Sema::call_user).
        v->assigned_under_varying = true;
        return;
    }
    if (ctx_.varying > v->varying_depth) {
        if (promote(v, loc, "it is assigned under a varying condition")) return;
        if (v->kind == VarKind::Param && dialect_.lenient())
            diags_.error(loc, fmt::format("cannot assign to uniform parameter '{}' under a varying condition: a "
                                          "parameter's storage class is part of the shader's interface, so it is not "
                                          "made varying for you; declare it varying, or assign it outside the "
                                          "condition",
                                          v->name));
        else
            diags_.error(loc, fmt::format("cannot assign to uniform variable '{}' under a varying condition (declare "
                                          "it varying, or assign it outside the condition)",
                                          v->name));
    }
}

// Production compilers made such a variable varying where RI 3.2 rejects
// it (docs/dialect.md, class 2). A parameter keeps its storage: the
// renderer binds it by its declared class.
bool Sema::promote(VarDecl* v, SourceLoc loc, const char* why) {
    VarDecl* target = v->extern_target ? v->extern_target : v;
    if (dialect_.strict || (target->kind != VarKind::Local && target->kind != VarKind::FunctionFormal)) return false;
    std::string text = fmt::format("uniform {} '{}' is made varying: {} (-std=ri32 rejects this)",
                                   target->kind == VarKind::Local ? "variable" : "formal", target->name, why);
    if (ctx_.function && !ctx_.function->called) ctx_.function->promotion_warnings.push_back({loc, text});
    else diags_.warning(loc, text);
    for (VarDecl* d : {v, target}) {
        d->storage = Storage::Varying;
        d->promoted = true;
    }
    promoted_ = true;
    return true;
}

VarDecl* Sema::check_lvalue(Expr& e, const char* what) {
    Expr* base = &e;
    if (e.kind == ExprKind::Index) base = e.args[0].get();
    // A global the dialect reads as another one (Ps in a surface) or as an
    // expression (I in a light) keeps its name in text.
    bool aliased = (base->kind == ExprKind::Binary && !base->text.empty()) ||
                   (base->kind == ExprKind::Name && base->var && base->var->kind == VarKind::Global &&
                    base->var->name != base->text);
    if (aliased && file_shader_) {
        diags_.error(base->loc, fmt::format("'{}' is read-only in {} shaders", base->text,
                                            shader_type_name(file_shader_->type)));
        return nullptr;
    }
    if (base->kind != ExprKind::Name) {
        if (!is_error(e.type)) diags_.error(e.loc, fmt::format("cannot {} an expression that is not a variable", what));
        return nullptr;
    }
    VarDecl* v = base->var;
    if (!v || is_error(v->type)) return nullptr;
    VarDecl* target = v->extern_target ? v->extern_target : v;
    if (target->kind == VarKind::Global) return use_global(target, base->loc, true) ? v : nullptr;
    // RI 3.2 sections 14.1 and 14.2: parameters and formals are read-only unless declared output.
    if ((target->kind == VarKind::Param || target->kind == VarKind::FunctionFormal) && !target->output) {
        bool param = target->kind == VarKind::Param;
        if (dialect_.strict || target->type.is_array()) {
            diags_.error(base->loc, fmt::format("{} '{}' is read-only; declare it 'output' to write it",
                                                param ? "parameter" : "formal", target->name));
            return nullptr;
        }
        // Aqsis's compiler takes it (docs/dialect.md, class 4): the body
        // writes its own copy.
        if (!target->written_as_copy)
            diags_.warning(base->loc,
                           param ? fmt::format("parameter '{}' is written but not declared 'output': the shader writes "
                                               "its own copy, which starts as the parameter's value and is not seen "
                                               "outside (-std=ri32 rejects this)",
                                               target->name)
                                 : fmt::format("formal '{}' is written but not declared 'output': the call writes its "
                                               "own copy of the argument, which the caller does not see (-std=ri32 "
                                               "rejects this)",
                                               target->name));
        target->written_as_copy = true;
    }
    return v;
}

TypeDesc Sema::ternary_expr(Expr& e, TypeDesc expected) {
    check_condition(*e.args[0], "'?:'");
    TypeDesc a = expr(*e.args[1], expected);
    TypeDesc b = expr(*e.args[2], expected);
    e.storage = join(e.args[0]->storage, join(e.args[1]->storage, e.args[2]->storage));
    if (is_error(a) || is_error(b)) return kErrorType;
    if (a == b) return a;
    if (a.is_float() && !b.is_array() && !b.is_string()) return b;
    if (b.is_float() && !a.is_array() && !a.is_string()) return a;
    if (a.is_pointlike() && b.is_pointlike()) return a;
    diags_.error(e.loc, fmt::format("the branches of '?:' are a {} and a {}", a.name(), b.name()));
    return kErrorType;
}

TypeDesc Sema::index_expr(Expr& e) {
    TypeDesc a = expr(*e.args[0]);
    TypeDesc i = expr(*e.args[1], TypeDesc(BaseType::Float));
    e.storage = join(e.args[0]->storage, e.args[1]->storage);
    if (is_error(a) || is_error(i)) return kErrorType;
    if (!i.is_float()) {
        diags_.error(e.args[1]->loc, fmt::format("an array index must be a float, not a {}", i.name()));
        return kErrorType;
    }
    const Expr& idx = *e.args[1];
    if (a.is_triple() && !a.is_array() && dialect_.lenient()) {
        // c[i] is comp(c, i), as PRMan has it for colors, and PRMan, Aqsis
        // and 3Delight for points, vectors and normals.
        if (idx.kind == ExprKind::Number && (idx.number < 0 || idx.number >= 3))
            diags_.error(idx.loc, fmt::format("index {} is out of range for the 3 components of a {}", idx.number,
                                              a.name()));
        return TypeDesc(BaseType::Float);
    }
    if (!a.is_array()) {
        diags_.error(e.loc, fmt::format("cannot index a {}: only arrays have elements (use xcomp/comp for components)",
                                        a.name()));
        return kErrorType;
    }
    if (idx.kind == ExprKind::Number && a.arraylen > 0 && (idx.number < 0 || idx.number >= a.arraylen))
        diags_.error(idx.loc, fmt::format("index {} is out of range for an array of {}", idx.number, a.arraylen));
    return a.element();
}

// `color rgb (1, 0, 0)`, `point world (0, 0, 0)`: a space name written as a
// name reads as a call of a function of that name; say what was meant. True
// (after reporting) for such a call to a function that does not exist.
bool Sema::unquoted_space(const Expr& cast, const Expr& a) {
    static const std::set<std::string> colors = {"rgb", "hsv", "hsl", "xyz", "XYZ", "xyY", "YIQ"};
    static const std::set<std::string> points = {"current", "object", "shader", "world", "camera",
                                                 "screen",  "raster", "NDC",    "eye"};
    if (!cast.text.empty() || a.kind != ExprKind::Call) return false;
    const auto& names = cast.cast_type.is_color() ? colors : points;
    if ((!cast.cast_type.is_triple() && !cast.cast_type.is_matrix()) || !names.count(a.text)) return false;
    if (!lookup_functions(a.text).empty() || builtins_.find(a.text)) return false;
    diags_.error(a.loc, fmt::format("'{}' is a space, and a space's name is a string: write {} \"{}\" (...)", a.text,
                                    cast.cast_type.name(), a.text));
    return true;
}

TypeDesc Sema::cast_expr(Expr& e) {
    TypeDesc to = e.cast_type;
    if (!to.is_color()) rename_eye_space(e.text);
    Expr& a = *e.args[0];
    if (unquoted_space(e, a)) return to;
    TypeDesc from = expr(a, to);
    e.storage = a.storage;
    if (is_error(from)) return to;
    bool ok = from == to || (from.is_float() && (to.is_triple() || to.is_matrix())) ||
              (from.is_triple() && to.is_triple());
    if (!ok) diags_.error(e.loc, fmt::format("cannot cast a {} to {}", from.name(), to.name()));
    if (a.is_relation && !to.is_float()) diags_.error(e.loc, "a comparison cannot be cast");
    return to;
}

TypeDesc Sema::tuple_expr(Expr& e, TypeDesc expected) {
    Storage st = Storage::Uniform;
    for (auto& a : e.args) {
        TypeDesc t = expr(*a, TypeDesc(BaseType::Float));
        st = join(st, a->storage);
        if (!is_error(t) && !t.is_float()) {
            diags_.error(a->loc, fmt::format("the components of a {} must be floats, not {}",
                                             e.args.size() == 16 ? "matrix" : "triple", t.name()));
        }
    }
    e.storage = st;
    if (e.args.size() == 16) return TypeDesc(BaseType::Matrix);
    // A bare triple takes its type from the context, and is a point otherwise.
    return expected.is_triple() ? expected : TypeDesc(BaseType::Point);
}

}  // namespace sheen
