// The semantic checker's state, shared by its files: sema.cpp (scopes,
// declarations, statements), sema_expr.cpp (expressions) and sema_call.cpp
// (calls and overload resolution). Not a public interface.
#pragma once

#include "ast.h"
#include "dialect.h"
#include "globals.h"
#include "registry.h"

#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace sheen {

// Can a value of type `from` be assigned to (or passed as) `to`?
// Floats promote to triples and matrices; points, vectors and normals mix.
bool assignable(TypeDesc to, TypeDesc from);
// Whether `from` is a whole array that may be assigned to `to`: where one
// of them has no fixed length (a resizable array, or an unsized formal
// bound to one), of the same element type; a fixed destination's length is
// checked when the code runs (docs/dialect.md, "Resizable arrays").
bool whole_array_assignment(TypeDesc to, TypeDesc from);

class Sema {
public:
    Sema(TranslationUnit& unit, const BuiltinRegistry& builtins, Diagnostics& diags, Dialect dialect)
        : unit_(unit), builtins_(builtins), diags_(diags), dialect_(dialect) {}
    bool run();

private:
    struct Scope {
        std::unordered_map<std::string, VarDecl*> vars;
        std::unordered_map<std::string, std::vector<FunctionDecl*>> functions;
        bool barrier = false;  // a function body: enclosing variables are hidden
    };
    // What the statement being checked sits inside.
    struct Context {
        FunctionDecl* function = nullptr;  // innermost function being checked, if any
        int loops = 0;                     // enclosing while/for loops in this function
        int varying = 0;                   // enclosing varying conditions
        int lighting = 0;                  // 1 inside illuminance, 2 inside illuminate/solar
    };

    TranslationUnit& unit_;
    const BuiltinRegistry& builtins_;
    Diagnostics& diags_;
    Dialect dialect_;
    std::vector<Scope> scopes_;
    std::unordered_map<std::string, VarDecl*> globals_;
    ShaderDecl* shader_ = nullptr;  // the shader being checked; null inside file-scope functions
    Context ctx_;
    bool promoted_ = false;  // a promote() in this pass: the pass runs again
    const ShaderDecl* file_shader_ = nullptr;  // the file's one shader, whose type its functions serve
    std::set<std::string> dialect_warned_;

    // sema.cpp
    void check_file();
    void push_scope(bool barrier = false) { scopes_.push_back(Scope{{}, {}, barrier}); }
    void pop_scope() { scopes_.pop_back(); }
    void declare_var(VarDecl* v);
    void declare_function(FunctionDecl* f);
    VarDecl* lookup_var(const std::string& name, bool through_barriers = false);
    VarDecl* global_var(const std::string& name);
    std::vector<FunctionDecl*> lookup_functions(const std::string& name);
    bool unquoted_space(const Expr& cast, const Expr& a);
    std::string suggestion(const std::string& name);
    void check_shader(ShaderDecl& s);
    void check_function(FunctionDecl& f);
    void check_params(std::vector<VarDeclPtr>& params);
    void check_var_decl(VarDecl& v);
    void check_initializer(VarDecl& v);
    void check_stmt(Stmt& s);
    void check_block(Stmt& s, bool new_scope = true);
    void check_condition(Expr& e, const char* what);
    void check_lighting_stmt(Stmt& s);
    void check_return(Stmt& s);
    bool use_global(VarDecl* g, SourceLoc loc, bool write);
    void check_global_use(const FunctionDecl::GlobalUse& use, SourceLoc call_loc);
    bool global_allowed(VarDecl* g, SourceLoc loc, bool write, bool in_lighting, SourceLoc call_loc);
    std::string ri32_refusal(const std::string& name, bool write, bool in_lighting) const;
    // sema_dialect.cpp: the dialect's globals (docs/dialect.md, class 3) and foreign names
    bool dialect_global_allowed(VarDecl* g, SourceLoc loc, bool write, std::string& refusal);
    bool dialect_global_alias(Expr& e, TypeDesc& type);
    void warn_dialect_once(const std::string& name, SourceLoc loc, const std::string& message);
    void take_illuminance_options(Stmt& s, std::vector<TypeDesc>& types);
    bool dialect_light_outside_illuminance(Expr& e, VarDecl* g, TypeDesc& type);
    // The operator ('=', '+', ...) of the assignment whose target name
    // assign_expr is typing, else 0: '=' writes the variable without reading it.
    char assigning_op_ = 0;
    void rename_foreign_function(Expr& call);
    void rayserver_as_builtin(Expr& call);
    void bring_from_world(ExprPtr& arg);

    // sema_expr.cpp
    TypeDesc expr(Expr& e, TypeDesc expected = TypeDesc());
    TypeDesc name_expr(Expr& e);
    TypeDesc unary_expr(Expr& e, TypeDesc expected);
    TypeDesc binary_expr(Expr& e, TypeDesc expected);
    TypeDesc binary_result(Expr& e, TypeDesc a, TypeDesc b);
    TypeDesc assign_expr(Expr& e);
    TypeDesc ternary_expr(Expr& e, TypeDesc expected);
    TypeDesc index_expr(Expr& e);
    TypeDesc cast_expr(Expr& e);
    TypeDesc tuple_expr(Expr& e, TypeDesc expected);
    // Checks that e can be written and returns the variable written (null if not).
    VarDecl* check_lvalue(Expr& e, const char* what);
    void check_store(VarDecl* target, Storage value_storage, SourceLoc loc);
    // Makes a uniform local or formal varying, with a warning saying why,
    // when the dialect allows it; false when it stays an error.
    bool promote(VarDecl* v, SourceLoc loc, const char* why);
    void require_assignable(TypeDesc to, Expr& from, const std::string& what);
    void fold_negated_literal(ExprPtr& value, const VarDecl* target);
    // "eye", RenderMan's old name of camera space, becomes "camera".
    void rename_eye_space(std::string& space) const {
        if (space == "eye" && dialect_.lenient()) space = "camera";
    }

    // sema_call.cpp
    TypeDesc call_expr(Expr& e, TypeDesc expected);
    // Whether `e` is the name of an array variable (texture(names[i], ...) indexes it).
    bool names_an_array(const Expr& e);
    TypeDesc call_user(Expr& e, std::vector<FunctionDecl*>& candidates, TypeDesc expected);
    TypeDesc call_builtin(Expr& e, const Builtin& b, TypeDesc expected);
    void report_no_match(Expr& e, const std::vector<std::string>& prototypes);
    void drop_soft_shadow_source(Expr& e);
    void mark_written_pair_values(Expr& e, const std::vector<const BuiltinParam*>& param_of);
};

}  // namespace sheen
