// A compiled shader's interface described for people and for programs: the
// text sltell prints, in the style of PRMan's sloinfo and Aqsis's aqsltell,
// and the JSON object of `sltell --json` (docs/sltell-json.md). Hosts such
// as the Python bindings reuse these rather than reading the symbol table.
#pragma once

#include "object.h"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace sheen {

// `surface "plastic"` and then each parameter in declaration order:
//     "Ka" "parameter uniform float"
//         Default value: 1
std::string param_info_text(const ShaderObject&);

// One parameter's description, such as "output parameter varying color[2]".
std::string param_declaration(const Symbol&);

// A parameter's default as param_info_text shows it: `1`, `[1 2 3]`,
// `"rgb" [1 1 1]`, `"current" [0 0 0]`, `"name"`, or
// `(computed when the shader runs)` when init code computes it.
std::string default_value_text(const Symbol&);

// The "needs" member of the --json object: what running the code can reach.
nlohmann::ordered_json needs_json(const ShaderObject&);

// The --json object; the schema is in docs/sltell-json.md.
nlohmann::ordered_json param_info_json(const ShaderObject&);

}  // namespace sheen
