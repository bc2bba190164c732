/* filterwidth.h, which the shader does not ship: slc finds Sheen's own. */
#include "filterwidth.h"

surface filterwidth_values(output varying float fw = 0, fwc = 0, fwp = 0, fo = 0)
{
    fw = filterwidth(3 * u + 5 * v);
    fwc = filterwidth(7);
    fwp = filterwidthp(point(3 * u, 5 * v, 0));
    fo = fadeout(2, 0.5, 1.5, u);
}
