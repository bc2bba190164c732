/* patterns.h, which the shader does not ship: slc finds Sheen's own. */
#include "patterns.h"

surface patterns(output varying float sq = 0, fa = 0, fss = 0, pu = 0, fp = 0, pt = 0, fpt = 0, fpt2 = 0,
                 sp = 0, fsp = 0, spt = 0)
{
    float x = mix(-1.3, 2.7, u) + 0.05 * v + 0.0123;  /* no x on an edge */
    sq = sqr(x);
    fa = filteredabs(x, 0.3);
    fss = filteredsmoothstep(0.2, 1.1, x, 0.4);
    pu = pulse(0.1, 0.9, x);
    fp = filteredpulse(0.1, 0.9, x, 0.35);
    pt = pulsetrain(0.4, 1.0, x);
    fpt = filteredpulsetrain(0.25, 0.7, x, 0.45);
    fpt2 = filteredpulsetrain(0.25, 0.7, x, 2.3);
    sp = smoothpulse(0.1, 0.4, 0.8, 1.5, x);
    fsp = filteredsmoothpulse(0.1, 0.4, 0.8, 1.5, x, 0.5);
    spt = smoothpulsetrain(0.1, 0.3, 0.5, 0.9, 1.2, x);
}
