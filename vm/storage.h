// Which symbols must be varying: the compiler infers its temporaries'
// storage with this, and the optimizer's uniform demotion re-infers locals'
// too, after the passes have removed what made them varying.
#pragma once

#include "object.h"

#include <cstdint>
#include <vector>

namespace sheen {

// Marks varying, to a fixed point, every symbol with inferred[symbol] set
// that receives a varying value or is written under varying control: a
// varying condition, a loop or function that some points leave early, or a
// lighting or gather body. Never makes anything uniform.
// Where home[symbol] is an instruction's index, only the varying control
// inside the construct that instruction begins counts for that symbol: the
// compiler's temporaries of a value stored into a uniform local declared in
// the same construct, which lives no longer than the construct does, so
// that the points the construct runs for all see the one value. An empty
// `home`, or kNoHome in it, counts all of it.
inline constexpr int kNoHome = -1;
void propagate_varying(ShaderObject&, const std::vector<uint8_t>& inferred, const std::vector<int>& home = {});
// inferred[] for the compiler: its temporaries.
std::vector<uint8_t> temporaries(const ShaderObject&);

}  // namespace sheen
