/* patterns.h -- the periodic and antialiased pattern functions of Apodaca
   and Gritz's *Advanced RenderMan* (2000), chapter 11: each filtered form
   is the mean of its unfiltered form over [x - dx/2, x + dx/2], a box
   filter of width dx, computed from the function's integral.

   sqr(x)                                   x * x
   filteredabs(x, dx)                       abs, box-filtered
   filteredsmoothstep(e0, e1, x, dx)        smoothstep, box-filtered
   pulse(edge0, edge1, x)                   1 on [edge0, edge1), else 0
   filteredpulse(edge0, edge1, x, dx)       pulse, box-filtered
   pulsetrain(edge, period, x)              pulse(edge, period, mod(x, period))
   filteredpulsetrain(edge, period, x, dx)  pulsetrain, box-filtered
   smoothpulse(e0, e1, e2, e3, x)           smoothstep(e0, e1, x) - smoothstep(e2, e3, x)
   filteredsmoothpulse(e0, e1, e2, e3, x, dx)
   smoothpulsetrain(e0, e1, e2, e3, period, x)

   The book's varyEach, tilepattern and basicbrick are not here (their
   random offsets are the book's own, which this text does not copy): a
   shader calling them is told the function is unknown.

   Sheen's own text, searched after the shader's folder and every -I, so a
   copy of the shader's own always wins; slc -nostdinc leaves it out
   (docs/dialect.md). */
#ifndef PATTERNS_H
#define PATTERNS_H 1

#ifndef FILTERWIDTH_H
#include "filterwidth.h"
#endif

float sqr(float x)
{
    return x * x;
}

/* The integral of abs from 0 to x is x |x| / 2. */
float filteredabs(float x, dx)
{
    float x0 = x - 0.5 * dx;
    float x1 = x + 0.5 * dx;
    return (x1 * abs(x1) - x0 * abs(x0)) / (2 * dx);
}

/* The integral of smoothstep(0, 1, t) = 3t^2 - 2t^3 from 0 to t: 0 below 0,
   t^3 - t^4/2 on [0, 1], t - 1/2 above; scaled to [e0, e1]. */
float filteredsmoothstep(float e0, e1, x, dx)
{
    float width = e1 - e0;
    float t0 = (x - 0.5 * dx - e0) / width;
    float t1 = (x + 0.5 * dx - e0) / width;
    float i0 = t0 <= 0 ? 0 : (t0 >= 1 ? t0 - 0.5 : t0 * t0 * t0 * (1 - 0.5 * t0));
    float i1 = t1 <= 0 ? 0 : (t1 >= 1 ? t1 - 0.5 : t1 * t1 * t1 * (1 - 0.5 * t1));
    return (i1 - i0) * width / dx;
}

float pulse(float edge0, edge1, x)
{
    return step(edge0, x) - step(edge1, x);
}

/* The length of [x - dx/2, x + dx/2] that lies in [edge0, edge1], over dx. */
float filteredpulse(float edge0, edge1, x, dx)
{
    float x0 = x - 0.5 * dx;
    float x1 = x0 + dx;
    return max(0, (min(x1, edge1) - max(x0, edge0)) / dx);
}

float pulsetrain(float edge, period, x)
{
    return pulse(edge, period, mod(x, period));
}

/* In units of the period the train is 1 on [edge/period, 1) of each
   period, so its integral from 0 to t is (1 - e) floor(t) + max(0,
   t - floor(t) - e), e = edge / period. */
float filteredpulsetrain(float edge, period, x, dx)
{
    float e = edge / period;
    float w = dx / period;
    float t0 = x / period - 0.5 * w;
    float t1 = t0 + w;
    float i0 = (1 - e) * floor(t0) + max(0, t0 - floor(t0) - e);
    float i1 = (1 - e) * floor(t1) + max(0, t1 - floor(t1) - e);
    return (i1 - i0) / w;
}

float smoothpulse(float e0, e1, e2, e3, x)
{
    return smoothstep(e0, e1, x) - smoothstep(e2, e3, x);
}

float filteredsmoothpulse(float e0, e1, e2, e3, x, dx)
{
    return filteredsmoothstep(e0, e1, x, dx) - filteredsmoothstep(e2, e3, x, dx);
}

float smoothpulsetrain(float e0, e1, e2, e3, period, x)
{
    return smoothpulse(e0, e1, e2, e3, mod(x, period));
}

#endif
