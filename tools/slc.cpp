// slc: compiles shading-language source files to Sheen object files.
#include "compile.h"

#include <sheen/version.h>

#include "command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string_view>

namespace {

constexpr int kExitCompileError = 1;
constexpr int kExitUsage = sheen::tools::kExitUsage;

bool write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    return bool(out.flush());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"slc: compile RenderMan shading language to Sheen object files", "slc"};
    std::vector<std::string> inputs;
    std::string output;
    sheen::CompileOptions options;
    int opt_level = 2;
    std::vector<std::string> pass_switches;
    bool preprocess_only = false, no_warnings = false;
    std::string warning_option;
    app.add_option("files", inputs, "shader source files (.sl)")->required();
    app.add_option("-o", output, "output file (only with one input); default <shadername>.slo");
    // Each list option takes one value per use, as cc's do: what follows it
    // (a file, another option) is not taken for a second value.
    app.add_option("-I", options.include_dirs, "add a directory to the #include search path")->allow_extra_args(false);
    app.add_option("-P", options.plugin_dirs, "add a folder to the plugin shadeop search path (before SHEEN_PLUGIN_PATH)")
        ->allow_extra_args(false);
    app.add_option("-D", options.defines, "define a macro: NAME or NAME=VALUE")->allow_extra_args(false);
    app.add_option("-U", options.undefines, "undefine a macro")->allow_extra_args(false);
    app.add_option("-O", opt_level, "optimization level: 0 (none), 1 (local passes) or 2 (all; the default)")
        ->check(CLI::Range(0, 2))
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);  // as cc does: the last -O wins
    std::vector<std::string> no_pass;
    for (const std::string& name : sheen::OptimizeOptions::pass_names()) no_pass.push_back("no-" + name);
    app.add_option("-f", pass_switches, fmt::format("-fno-PASS turns one optimizer pass off: {}",
                                                    fmt::join(sheen::OptimizeOptions::pass_names(), ", ")))
        ->check(CLI::IsMember(no_pass))
        ->allow_extra_args(false);
    app.add_flag("-E", preprocess_only, "print the preprocessed source and stop");
    app.add_option("-W", warning_option, "-Werror: treat warnings as errors")->check(CLI::IsMember({"error"}));
    app.add_flag("-w", no_warnings, "suppress warnings");
    bool no_std_include = false;
    app.add_flag("--nostdinc", no_std_include,
                 "-nostdinc: do not search Sheen's own include directory (Advanced RenderMan's headers, normals.h: "
                 "docs/dialect.md)");
    std::string standard;
    app.add_option("--std", standard,
                   "-std=ri32: RI 3.2 as written, rejecting the production dialect that is accepted by default "
                   "(docs/dialect.md)")
        ->check(CLI::IsMember({"ri32"}));
    app.set_version_flag("--version", fmt::format("slc (Sheen) {}", SHEEN_VERSION_STRING));
    // -std=ri32 and -nostdinc are spelled as C compilers spell them; CLI11
    // takes one-letter options after a single dash, so it reads them as
    // --std and --nostdinc.
    std::vector<std::string> args;
    for (int i = argc - 1; i > 0; --i) {
        std::string_view arg(argv[i]);
        args.push_back(arg.starts_with("-std") || arg == "-nostdinc" ? "-" + std::string(arg) : std::string(arg));
    }
    if (auto status = sheen::tools::parse_command_line(app, args)) return *status;
    if (!output.empty() && inputs.size() > 1) {
        std::cerr << "slc: error: -o needs exactly one input file\n";
        return kExitUsage;
    }
    options.optimize = sheen::OptimizeOptions::level(opt_level);
    options.dialect.strict = standard == "ri32";
    options.shader_include_dir = !no_std_include;
    for (const std::string& s : pass_switches) options.optimize.disable(s.substr(3));

    int status = 0;
    for (const std::string& input : inputs) {
        if (std::ifstream probe(input); !probe) {
            std::cerr << fmt::format("slc: error: cannot open '{}': {}\n", input, std::strerror(errno));
            status = kExitCompileError;
            continue;
        }
        sheen::SourceManager sources;
        sheen::Diagnostics diags(sources, std::cerr);
        diags.set_sorted(true);
        diags.set_warnings_are_errors(warning_option == "error");
        diags.set_warnings_suppressed(no_warnings);
        if (preprocess_only) {
            auto text = sheen::preprocess_only(input, options, diags);
            if (text) std::cout << *text;
            if (!text || diags.error_count() > 0) status = kExitCompileError;
            continue;
        }
        auto object = sheen::compile_file(input, options, diags);
        if (!object) {
            status = kExitCompileError;
            continue;
        }
        std::string path = output.empty() ? object->name + ".slo" : output;
        if (!write_file(path, sheen::write_object(*object))) {
            std::cerr << fmt::format("slc: error: cannot write {}\n", path);
            status = kExitCompileError;
        }
    }
    return status;
}
