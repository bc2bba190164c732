// The checker's part of the production dialect's globals (docs/dialect.md,
// class 3): variables that RI 3.2's tables do not give a shader type, taken
// as the established implementations take them, with a warning; and the
// name of another language's built-in that public shaders call.
#include "sema_impl.h"

#include "dialect_globals.h"
#include "globals.h"

#include <fmt/format.h>

namespace sheen {

void Sema::warn_dialect_once(const std::string& name, SourceLoc loc, const std::string& message) {
    // Once per name: a shader that uses it does so on purpose.
    if (dialect_warned_.insert(name).second) diags_.warning(loc, message + " (-std=ri32 rejects this)");
}

// A use that RI 3.2's table for this shader type refuses (`refusal` says
// why): allowed, with a warning, when the dialect has the variable there
// with that access. A write of one the dialect has there read-only is
// refused as that (`refusal` is rewritten to say so).
bool Sema::dialect_global_allowed(VarDecl* g, SourceLoc loc, bool write, std::string& refusal) {
    if (dialect_.strict) return false;
    const DialectGlobal* d = find_dialect_global(shader_->type, g->name);
    if (!d) return false;
    if (write && d->access != GlobalAccess::ReadWrite) {
        refusal = fmt::format("'{}' is read-only in {} shaders: {}", g->name, shader_type_name(shader_->type), d->why);
        return false;
    }
    warn_dialect_once(g->name, loc, fmt::format("{} in RI 3.2; {}", refusal, d->why));
    return true;
}

// A surface's or volume's L, Cl or Ol read in its body outside any
// illuminance, where RI 3.2 defines them only inside: lucille's and
// openRender's shaders read them so, and Aqsis's checker has no such rule.
// They read 0 there (what a loop's last light left would depend on the
// lights), with a warning. e becomes the cast of 0 to the variable's type.
bool Sema::dialect_light_outside_illuminance(Expr& e, VarDecl* g, TypeDesc& type) {
    if (dialect_.strict || assigning_op_ || ctx_.function || ctx_.lighting || !shader_) return false;
    const GlobalInfo* info = find_global(shader_->type, g->name);
    if (!info || info->access == GlobalAccess::None || info->scope != GlobalScope::IlluminanceBody) return false;
    warn_dialect_once(g->name + ":outside-illuminance", e.loc,
                      fmt::format("'{}' is available only inside an illuminance statement in RI 3.2; outside one it "
                                  "reads 0 here",
                                  g->name));
    auto zero = std::make_unique<Expr>(ExprKind::Number, e.loc);
    e.kind = ExprKind::Cast;
    e.cast_type = g->type;
    e.text.clear();  // a cast's space
    e.args.clear();
    e.args.push_back(std::move(zero));
    type = cast_expr(e);
    return true;
}

// A global that reads as something else in this file's shader type: Ps in
// a surface reads P, I in a light is Ps - E. Rewrites e in place (keeping
// the name in text, so that writing it is refused) and gives its type.
bool Sema::dialect_global_alias(Expr& e, TypeDesc& type) {
    if (dialect_.strict || !file_shader_) return false;
    const DialectGlobal* d = find_dialect_global(file_shader_->type, e.text);
    if (!d || !d->reads) return false;
    warn_dialect_once(e.text, e.loc,
                        fmt::format("'{}' is not a global variable of {} shaders in RI 3.2; {}", e.text,
                                    shader_type_name(file_shader_->type), d->why));
    if (std::string_view(d->reads) == "P") {
        VarDecl* p = global_var("P");
        e.var = p;
        e.storage = p->storage;
        use_global(p, e.loc, false);
        type = p->type;
        return true;
    }
    // Ps - E
    auto name = [&](const char* n) {
        auto x = std::make_unique<Expr>(ExprKind::Name, e.loc);
        x->text = n;
        return x;
    };
    e.kind = ExprKind::Binary;
    e.binop = BinOp::Sub;
    e.args.clear();
    e.args.push_back(name("Ps"));
    e.args.push_back(name("E"));
    type = binary_expr(e, TypeDesc());
    return true;
}

// A built-in of another shading language that a public RSL shader calls
// under that language's name, where RSL's built-in does the same thing:
// Houdini VEX's `ptransform(tospace, p)` is RSL's `transform` of a point
// (Essential RenderMan's noise shaders in the rayer repository call it).
// The call is renamed, with a warning once a file; the shader's own function of that
// name wins, as it is looked up first.
void Sema::rename_foreign_function(Expr& call) {
    if (dialect_.strict || call.text != "ptransform") return;
    warn_dialect_once(call.text, call.loc,
                        "'ptransform' is not a RenderMan function: it is Houdini VEX's name for the transform of "
                        "a point, and is compiled as 'transform'");
    call.text = "transform";
}

// BMRT's ray server for PRMan (Advanced RenderMan's rayserver.h, which
// K-3D, RIBMosaic and the book's shaders include): the header turns
// trace(P, R), visibility(P1, P2), rayhittest(P, R, Ph, Nh) and BMRT's
// fulltrace(P, R, ...) into calls of rayserver() with P and R in "world"
// space, for a DSO that asked BMRT. Sheen traces itself, so each form is
// compiled as the built-in it stands for, of P and R brought back from
// "world" space; the hits come back in the shader's space, as BMRT's own
// functions give them. The header's areashadow form stays an unknown call,
// and a plugin that exports rayserver() is called as itself.
void Sema::rayserver_as_builtin(Expr& call) {
    if (dialect_.strict || call.text != "rayserver" || builtins_.find(call.text)) return;
    const char* builtin = nullptr;
    size_t n = call.args.size();
    if (n < 2 || call.args[0]->type != TypeDesc(BaseType::Point)) return;
    TypeDesc second = call.args[1]->type;
    if (n == 2 && second == TypeDesc(BaseType::Point)) builtin = "visibility";
    else if (second != TypeDesc(BaseType::Vector)) return;
    else if (n == 2) builtin = "trace";
    else if (n == 4) builtin = "rayhittest";
    else if (n == 8) builtin = "fulltrace";
    else return;
    warn_dialect_once(call.text, call.loc,
                      fmt::format("'rayserver' is the ray server DSO of Advanced RenderMan's rayserver.h: compiled as "
                                  "the built-in {}() it stands for, from \"world\" space",
                                  builtin));
    for (size_t k = 0; k < 2; ++k) bring_from_world(call.args[k]);
    call.text = builtin;
}

// arg, a typed point or vector in "world" space: transform("world",
// "current", arg) or vtransform(...), typed.
void Sema::bring_from_world(ExprPtr& arg) {
    auto call = std::make_unique<Expr>(ExprKind::Call, arg->loc);
    call->text = arg->type == TypeDesc(BaseType::Point) ? "transform" : "vtransform";
    for (const char* space : {"world", "current"}) {
        auto name = std::make_unique<Expr>(ExprKind::String, arg->loc);
        name->text = space;
        expr(*name);
        call->args.push_back(std::move(name));
    }
    call->args.push_back(std::move(arg));
    call->type = call_builtin(*call, *builtins_.find(call->text), TypeDesc());
    arg = std::move(call);
}

// PRMan 13's and 3Delight's option list after illuminance's own arguments
// ("name", value pairs; docs/dialect.md, class 1), taken out of the
// arguments so that the statement has RI 3.2's form afterwards:
// "light:NAME", variable receives the light's output NAME in each
// iteration, as lightsource("NAME", variable) at the top of the body does;
// "lightcache", "reuse" or "refresh" changes nothing (each light runs once
// per point for a request, docs/lights.md); "send:light:NAME", value, which
// would set the lights' parameter NAME for the loop, is not supported and
// is ignored with a warning, as any other option is.
void Sema::take_illuminance_options(Stmt& s, std::vector<TypeDesc>& types) {
    if (dialect_.strict) return;
    size_t first = !types.empty() && types[0].is_string() ? 1 : 0;
    if (types.size() < first + 2) return;
    size_t options = types[first + 1].is_string() ? first + 1 : first + 3;
    if (options >= s.args.size() || (s.args.size() - options) % 2 != 0) return;  // the caller says what is wrong
    for (size_t i = options; i < s.args.size(); i += 2)
        if (s.args[i]->kind != ExprKind::String) return;
    auto body = std::make_unique<Stmt>(StmtKind::Block, s.loc);
    for (size_t i = options; i < s.args.size(); i += 2) {
        const std::string& name = s.args[i]->text;
        if (name.starts_with("light:") && name.size() > 6) {
            auto call = std::make_unique<Expr>(ExprKind::Call, s.args[i]->loc);
            call->text = "lightsource";
            auto output = std::make_unique<Expr>(ExprKind::String, s.args[i]->loc);
            output->text = name.substr(6);
            call->args.push_back(std::move(output));
            call->args.push_back(std::move(s.args[i + 1]));
            auto receive = std::make_unique<Stmt>(StmtKind::Expr, call->loc);
            receive->expr = std::move(call);
            body->body.push_back(std::move(receive));
        } else if (name == "lightcache") {
            // nothing to do: see above
        } else if (name.starts_with("send:light:")) {
            diags_.warning(s.args[i]->loc,
                           fmt::format("illuminance option '{}' is not supported yet and is ignored: the lights run "
                                       "with their own value of '{}'",
                                       name, name.substr(11)));
        } else {
            diags_.warning(s.args[i]->loc, fmt::format("unknown illuminance option '{}' is ignored", name));
        }
    }
    s.args.resize(options);
    types.resize(options);
    if (body->body.empty()) return;
    body->body.push_back(std::move(s.body[0]));
    s.body[0] = std::move(body);
}

}  // namespace sheen
