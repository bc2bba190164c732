// Lowers a checked shader to the instructions of an object file: user
// functions are inlined (the language has no recursion), control flow
// becomes structured blocks, and the needs of the shader (globals read and
// written, derivatives, lights, textures, rays) are computed from the result.
#pragma once

#include "ast.h"

#include "object.h"

namespace sheen {

ShaderObject lower(const ShaderDecl& shader, Diagnostics& diags);

// The value of an expression that is constant at compile time: numbers,
// strings, triples and matrices built from them, arithmetic, and the pure
// math builtins, converted to type `as` (a float widens to a triple or to
// a matrix). Returns false when the expression is not constant. A value
// given in a named space (`point "shader" (0,0,1)`) folds only when `space`
// can receive the space's name.
bool fold_constant(const Expr& e, TypeDesc as, ConstValue& out, std::string* space = nullptr);

}  // namespace sheen
