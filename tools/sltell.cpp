// sltell: describe a compiled shader's parameters, like PRMan's sloinfo.
//   sltell [--json] [-p searchpath]... shader
// The formatting lives in vm/param_info so that other hosts can reuse it;
// this file only finds the object file and prints.
#include "object.h"
#include "param_info.h"

#include "command_line.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdlib>  // getenv
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr int kExitCannotRead = 1;

// The directories of colon-separated search paths; empty entries are skipped.
std::vector<std::string> search_dirs(const std::vector<std::string>& paths) {
    std::vector<std::string> dirs;
    for (const std::string& path : paths) {
        size_t begin = 0;
        while (begin <= path.size()) {
            size_t end = std::min(path.find(':', begin), path.size());
            if (end > begin) dirs.push_back(path.substr(begin, end - begin));
            begin = end + 1;
        }
    }
    return dirs;
}

bool is_file(const std::filesystem::path& p) {
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

// NAME.slo, or NAME when it already ends in .slo.
std::string object_file_name(const std::string& shader) {
    return shader.ends_with(".slo") ? shader : shader + ".slo";
}

// The object file `shader` names: a path as given when it has a directory
// in it; otherwise NAME.slo (NAME when it already ends in .slo) in the
// first directory of the search path that has it, and last a file of that
// name in the current directory.
std::optional<std::string> find_object(const std::string& shader, const std::vector<std::string>& dirs) {
    if (shader.find('/') != std::string::npos) return shader;
    std::string file = object_file_name(shader);
    for (const std::string& dir : dirs) {
        std::filesystem::path candidate = std::filesystem::path(dir) / file;
        if (is_file(candidate)) return candidate.string();
    }
    if (is_file(shader)) return shader;
    return std::nullopt;
}

int cannot_read(const std::string& message) {
    fmt::print(stderr, "sltell: error: {}\n", message);
    return kExitCannotRead;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Describe a compiled shader (.slo): its kind, name and parameters.", "sltell"};
    bool json = false;
    std::vector<std::string> paths;
    std::string shader;
    app.add_flag("--json", json, "Print one JSON object (see docs/sltell-json.md)");
    app.add_option("-p,--path", paths,
                   "Colon-separated directories to look for NAME.slo in; may repeat (default: ., then "
                   "$SHEEN_SHADER_PATH)")
        ->allow_extra_args(false);
    app.add_option("shader", shader, "An object file, or a shader name looked up in the search path")->required();
    if (auto status = sheen::tools::parse_command_line(app, argc, argv)) return *status;

    if (paths.empty()) paths.push_back(".");
    if (const char* env = std::getenv("SHEEN_SHADER_PATH")) paths.push_back(env);
    std::vector<std::string> dirs = search_dirs(paths);
    std::optional<std::string> file = find_object(shader, dirs);
    if (!file)
        return cannot_read(fmt::format("cannot find shader \"{}\": no {} in the search path \"{}\"", shader,
                                       object_file_name(shader), fmt::join(dirs, ":")));

    sheen::ShaderObject object;
    try {
        object = sheen::load_object(*file);
    } catch (const sheen::ObjectFormatError& e) {
        return cannot_read(e.what());
    }
    if (json)
        std::cout << sheen::param_info_json(object).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
                  << '\n';
    else
        std::cout << sheen::param_info_text(object);
    return 0;
}
