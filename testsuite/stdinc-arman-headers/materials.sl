/* material.h, which the shader does not ship: slc finds Sheen's own (and
   the locillum.h it includes). */
#include "material.h"

surface materials(output varying color plastic = 0, matte = 0, metal = 0, clay = 0, clay0 = 0, glossy = 0)
{
    normal Nf = faceforward(normalize(N), I);
    color base = color(0.8, 0.5, 0.25);
    plastic = MaterialPlastic(Nf, base, 1, 0.7, 0.4, 0.2);
    matte = MaterialMatte(Nf, base, 1, 0.7);
    metal = MaterialRoughMetal(Nf, base, 1, 0.7, 0.4, 0.2);
    clay = MaterialClay(Nf, base, 1, 0.7, 0.6);
    clay0 = MaterialClay(Nf, base, 1, 0.7, 0);
    glossy = LocIllumGlossy(Nf, -normalize(I), 0.2, 0.5);
}
