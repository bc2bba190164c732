#include "shader_library.h"

#include "installed_dirs.h"

#include <fmt/format.h>
#include <glm/gtc/matrix_inverse.hpp>

#include <filesystem>
#include <sstream>

#ifndef SHEEN_STANDARD_SHADER_DIR
#define SHEEN_STANDARD_SHADER_DIR "shaders"
#endif

namespace sheen::render {

std::string standard_shader_dir() {
    return installed_share_dir("shaders").value_or(SHEEN_STANDARD_SHADER_DIR);  // else running from a build tree
}

std::vector<std::string> expand_search_path(const std::string& value, const std::vector<std::string>& previous,
                                            const std::vector<std::string>& defaults) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(value);
    while (std::getline(in, item, ':')) {
        if (item == "&") out.insert(out.end(), previous.begin(), previous.end());
        else if (item == "@") out.insert(out.end(), defaults.begin(), defaults.end());
        else if (!item.empty()) out.push_back(item);
    }
    return out;
}

std::shared_ptr<const ShaderMaster> ShaderLibrary::load(const std::string& name,
                                                        const std::vector<std::string>& path) {
    namespace fs = std::filesystem;
    std::vector<std::string> dirs = path;
    dirs.push_back(standard_shader_dir());
    std::string file;
    std::string leaf = name.size() > 4 && name.ends_with(".slo") ? name : name + ".slo";
    if (fs::path(leaf).is_absolute() && fs::exists(leaf)) file = leaf;
    for (const std::string& d : dirs) {
        if (!file.empty()) break;
        fs::path candidate = fs::path(d) / leaf;
        if (fs::exists(candidate)) file = candidate.string();
    }
    if (file.empty()) {
        std::string searched;
        for (const std::string& d : dirs) searched += (searched.empty() ? "" : ", ") + d;
        throw RibError(fmt::format("shader \"{}\" not found (searched {})", name, searched));
    }
    std::lock_guard<std::mutex> lock(mutex_);
    auto& master = masters_[file];
    if (!master) {
        try {
            master = ShaderMaster::load(file);
        } catch (const ObjectFormatError& e) {
            masters_.erase(file);
            throw RibError(fmt::format("shader \"{}\": {}: {}", name, file, e.what()));
        }
    }
    return master;
}

void bind_params(ShaderInstance& instance, const ParamList& params, const glm::mat4& shader_to_camera,
                 std::vector<std::string>& warnings) {
    const ShaderObject& object = instance.master().object();
    glm::mat3 vectors(shader_to_camera), normals = glm::inverseTranspose(glm::mat3(shader_to_camera));
    for (const Param& p : params.params) {
        const Symbol* sym = object.find_symbol(p.name);
        if (!sym || sym->kind != SymbolKind::Param) {
            warnings.push_back(fmt::format("shader \"{}\" has no parameter \"{}\"; ignored", object.name, p.name));
            continue;
        }
        try {
            if (sym->type.base == BaseType::String) {
                if (p.strings.empty()) throw UsageError("expected strings");
                instance.set_param(p.name, p.strings);
                continue;
            }
            std::vector<float> values = p.floats;
            if (values.empty()) throw UsageError("expected numbers");
            BaseType b = sym->type.base;
            if (b == BaseType::Point || b == BaseType::Vector || b == BaseType::Normal) {
                for (size_t i = 0; i + 2 < values.size(); i += 3) {
                    glm::vec3 v(values[i], values[i + 1], values[i + 2]);
                    if (b == BaseType::Point) v = glm::vec3(shader_to_camera * glm::vec4(v, 1));
                    else if (b == BaseType::Vector) v = vectors * v;
                    else v = normals * v;
                    values[i] = v.x, values[i + 1] = v.y, values[i + 2] = v.z;
                }
            }
            instance.set_param(p.name, std::move(values));
        } catch (const UsageError& e) {
            warnings.push_back(fmt::format("shader \"{}\" parameter \"{}\": {}; ignored", object.name, p.name,
                                           e.what()));
        }
    }
}

}  // namespace sheen::render
