// Which formal of a builtin signature each argument of a call binds to.
#pragma once

#include "registry.h"

#include <vector>

namespace sheen {

// For a call with `nargs` arguments that matches `sig`: the formal of each
// argument (a Repeated, OptionPairs or FormatArgs formal takes all the
// arguments it covers). Arguments beyond the formals map to nullptr.
std::vector<const BuiltinParam*> bind_arguments(const BuiltinSignature& sig, size_t nargs);

}  // namespace sheen
