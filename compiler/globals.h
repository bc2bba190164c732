// The predefined variables of each shader type and who may read and write
// them (RI 3.2 tables 12.1 to 12.5; rsl-reference.md section 2).
#pragma once

#include "ast.h"

#include <string_view>

namespace sheen {

enum class GlobalAccess : uint8_t { None, Read, ReadWrite };

// Where a variable exists only inside a lighting statement: L, Cl and Ol in
// surfaces and volumes (inside illuminance), L in lights (inside illuminate/solar).
enum class GlobalScope : uint8_t { Anywhere, IlluminanceBody, LightBody };

struct GlobalInfo {
    const char* name;
    TypeDesc type;
    Storage storage;
    GlobalAccess access;
    GlobalScope scope;
};

// The global `name` as seen from a shader of `type`; access None when that
// shader type has no such variable (or nullptr when no shader type has it).
const GlobalInfo* find_global(ShaderType type, std::string_view name);
// Every global name of any shader type, for "did you mean" hints.
const std::vector<std::string_view>& all_global_names();
const char* shader_type_name(ShaderType);

}  // namespace sheen
