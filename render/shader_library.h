// Shaders by name: found on the shader search path as NAME.slo, loaded once
// per frame set (masters are shared by every instance), and instances made
// from a RIB parameter list.
#pragma once

#include "params.h"

#include <shader.h>

#include <glm/glm.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace sheen::render {

// The directory of the standard shaders, which every shader search path
// ends with: an installed slrender's PREFIX/share/sheen/shaders, or the ones
// this build compiled (build/shaders).
std::string standard_shader_dir();

// Expands a searchpath value: ':'-separated, '&' is the path before, '@'
// the default one.
std::vector<std::string> expand_search_path(const std::string& value, const std::vector<std::string>& previous,
                                            const std::vector<std::string>& defaults);

class ShaderLibrary {
public:
    // Finds NAME.slo (or NAME as a path) on `path`, then in the standard
    // directory; throws RibError naming the directories searched, or the
    // object file's problem.
    std::shared_ptr<const ShaderMaster> load(const std::string& name, const std::vector<std::string>& path);

private:
    std::mutex mutex_;
    std::map<std::string, std::shared_ptr<const ShaderMaster>> masters_;  // by file
};

// Binds a RIB parameter list to an instance. Numbers of point, vector and
// normal parameters are in "shader" space (the current space of the
// request) and become camera space, as RI 3.2 says; a parameter the shader
// lacks, or of the wrong size, is a warning in `warnings` and is skipped.
void bind_params(ShaderInstance& instance, const ParamList& params, const glm::mat4& shader_to_camera,
                 std::vector<std::string>& warnings);

}  // namespace sheen::render
