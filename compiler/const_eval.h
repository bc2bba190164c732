// Compile-time evaluation by the interpreter itself: a parameter default
// such as `radians(30)` or `color "hsv" (0, 1, 1)` is computed by running
// its instructions with the runtime's kernels, so that a folded value is
// exactly what the shader would have computed (OSL and Lua fold the same way).
#pragma once

#include "object.h"

namespace sheen {

// If the instructions [begin, end) of `obj` read only constants and their
// own temporaries, and call nothing that depends on the scene, the host or
// chance, runs them and returns in `out` the value they leave in symbol
// `target`. Returns false (leaving the code to run time) when they cannot be
// folded, when running them reports an error, or when the value is not finite.
bool evaluate_constant(const ShaderObject& obj, int begin, int end, int target, ConstValue& out);

}  // namespace sheen
