// What running a shader can reach: the globals it reads and writes, those
// whose derivatives it takes, whether it calls lights (and of which
// categories), the textures it can look up and whether it traces rays.
// Hosts use these to compute only what is read.
#pragma once

#include "object.h"

namespace sheen {

// Recomputes the needs fields of the object from its code.
void compute_needs(ShaderObject&);

}  // namespace sheen
