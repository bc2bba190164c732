// The compiler as one call: preprocess, lex, parse, check, lower, optimize.
#pragma once

#include "dialect.h"
#include "diagnostics.h"
#include "object.h"
#include "optimize.h"

#include <optional>
#include <string>
#include <vector>

namespace sheen {

struct CompileOptions {
    std::vector<std::string> include_dirs;  // -I
    std::vector<std::string> defines;       // -D NAME[=VALUE]
    std::vector<std::string> undefines;     // -U NAME
    // -P DIR: folders with plugin shadeops, searched before SHEEN_PLUGIN_PATH
    // and the host's setting (shadeops/plugins.h).
    std::vector<std::string> plugin_dirs;
    OptimizeOptions optimize = OptimizeOptions::level(2);  // -O0, -O1, -O2 and -fno-PASS
    Dialect dialect;                                       // -std=ri32
    bool shader_include_dir = true;  // search Sheen's own include directory last (-nostdinc: not)
};

// Sheen's own shader include directory: PREFIX/share/sheen/include of the
// installed tools or libsheen, the Python package's share/sheen/include,
// or the source tree's when running from a build.
std::string shader_include_dir();

// The preprocessed text of a file (slc -E), or nullopt after errors.
std::optional<std::string> preprocess_only(const std::string& path, const CompileOptions&, Diagnostics&);

// Compiles a file, or text held in memory; returns the shader, or nullopt
// when errors were reported.
std::optional<ShaderObject> compile_file(const std::string& path, const CompileOptions&, Diagnostics&);
std::optional<ShaderObject> compile_text(const std::string& name, const std::string& text, const CompileOptions&,
                                         Diagnostics&);

}  // namespace sheen
