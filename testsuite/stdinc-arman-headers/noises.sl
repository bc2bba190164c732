/* noises.h, which the shader does not ship: slc finds Sheen's own (and the
   filterwidth.h and patterns.h it includes). */
#include "noises.h"

surface noises(output varying float sn = 0, snxy = 0, fsn = 0, fb = 0, fbd = 0, tb = 0, vl0 = 0, vl = 0,
               vlfb = 0, vf1 = 0, vf2 = 0, vf3 = 0, jf1 = 0, jf2 = 0, jf12 = 0;
               output varying vector vsn = 0, vfb = 0;
               output varying point pos1 = 0, pos2 = 0)
{
    point p = point(0.9 * u + 0.3, 0.7 * v + 0.1, 0.77);
    sn = snoise(p);
    snxy = snoisexy(4 * u, 4 * v);
    vsn = vsnoise(p);
    fsn = filteredsnoise(p, 0.5);
    fb = fBm(p, 0.1, 4, 2, 0.5);
    fbd = fBm_default(p);
    vfb = vfBm(p, 0.1, 4, 2, 0.5);
    tb = turbulence(p, 0.1, 4, 2, 0.5);
    vl0 = VLNoise(p, 0);
    vl = VLNoise(p, 1.5);
    vlfb = VLfBm(p, 0.1, 4, 2, 0.5, 0);
    /* without jitter the feature points are the cells' centres */
    voronoi_f1f2_3d(5 * p, 0, vf1, pos1, vf2, pos2);
    voronoi_f1_3d(5 * p, 0, vf3, pos2);
    /* with jitter: f1 is the distance to pos1, and f2 is no nearer */
    float f1, f2;
    point q1, q2;
    voronoi_f1f2_3d(5 * p, 1, f1, q1, f2, q2);
    jf1 = f1 - distance(q1, 5 * p);
    jf2 = f2 - distance(q2, 5 * p);
    jf12 = f2 >= f1 ? 1 : 0;
}
