#include "compile.h"

#include "lexer.h"
#include "code_edit.h"
#include "installed_dirs.h"
#include "lower.h"
#include "parser.h"
#include "plugins.h"
#include "preprocess.h"
#include "registry.h"
#include "sema.h"

#include <vector>

namespace sheen {

namespace {

PreprocessOptions preprocess_options(const CompileOptions& o) {
    PreprocessOptions p;
    p.include_dirs = o.include_dirs;
    p.defines = o.defines;
    p.undefines = o.undefines;
    if (o.shader_include_dir) p.system_dirs = {shader_include_dir()};
    p.dialect = o.dialect;
    return p;
}

// The built-ins and the plugin shadeops on the search path; a plugin that
// cannot be used is a warning (a call of its functions is then an error).
BuiltinRegistry builtins_with_plugins(const CompileOptions& o, int file, Diagnostics& diags) {
    std::vector<std::string> path = plugin_search_path(o.plugin_dirs);
    std::vector<std::string> problems;
    // Names the object code gives operations: a plugin function may not take one.
    auto reserved = [](const std::string& n) {
        Op op(n);
        return op.known() || op.control();
    };
    BuiltinRegistry r = plugin_registry(path, reserved, &problems);
    r.set_plugin_search(describe_search_path(path));
    for (const std::string& p : problems) diags.warning({file, 0, 0}, p);
    return r;
}

std::optional<ShaderObject> compile_preprocessed(const std::string& name, const std::string& text,
                                                 const CompileOptions& o, Diagnostics& diags) {
    const OptimizeOptions& optimization = o.optimize;
    int file = diags.sources().find_or_load(name);
    std::vector<Token> tokens = lex(text, file, diags, o.dialect);
    TranslationUnit unit = parse(tokens, diags, o.dialect);
    if (diags.too_many_errors()) return std::nullopt;
    // Lowering reads the signatures calls resolved to: the registry outlives it.
    BuiltinRegistry builtins = builtins_with_plugins(o, file, diags);
    bool ok = analyze(unit, builtins, diags, o.dialect);
    if (unit.shaders.empty() && diags.error_count() == 0)
        diags.error({file, 0, 0}, "no shader in this file (expected surface, displacement, light, volume or imager)");
    if (!ok || unit.shaders.empty()) return std::nullopt;
    ShaderObject obj = lower(*unit.shaders[0], diags, o.dialect);
    if (diags.error_count() > 0) return std::nullopt;
    if (optimization.any()) {
        optimize(obj, optimization);
        drop_unused_symbols(obj);
    }
    return obj;
}

}  // namespace

std::string shader_include_dir() {
    return installed_share_dir("include").value_or(SHEEN_SHADER_INCLUDE_DIR);  // else running from a build tree
}

std::optional<std::string> preprocess_only(const std::string& path, const CompileOptions& o, Diagnostics& diags) {
    return preprocess_file(path, preprocess_options(o), diags);
}

namespace {

// What the lexer reads: with the markers that name macro expansions.
PreprocessOptions compiler_preprocess_options(const CompileOptions& o) {
    PreprocessOptions p = preprocess_options(o);
    p.mark_expansions = true;
    return p;
}

}  // namespace

// Preprocessing errors stop the compile: what follows a missing header or a
// broken directive would only be consequences of it.
std::optional<ShaderObject> compile_file(const std::string& path, const CompileOptions& o, Diagnostics& diags) {
    std::optional<std::string> text = preprocess_file(path, compiler_preprocess_options(o), diags);
    if (!text || diags.error_count() > 0) return std::nullopt;
    return compile_preprocessed(path, *text, o, diags);
}

std::optional<ShaderObject> compile_text(const std::string& name, const std::string& source, const CompileOptions& o,
                                         Diagnostics& diags) {
    std::optional<std::string> text = preprocess_text(name, source, compiler_preprocess_options(o), diags);
    if (!text || diags.error_count() > 0) return std::nullopt;
    return compile_preprocessed(name, *text, o, diags);
}

}  // namespace sheen
