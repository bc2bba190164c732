/* filterwidth.h -- how wide a filter a value needs at this point: the API of
   the header of this name in Apodaca and Gritz's *Advanced RenderMan*
   (2000), chapter 11, which shaders include without shipping it.

   MINFILTWIDTH          the narrowest width answered (a shader may #define
                         its own first)
   filterwidth(x)        the change of the float x across one micropolygon:
                         |dx/du| du + |dx/dv| dv, at least MINFILTWIDTH
   filterwidthp(p)       the same for a point: the square root of the area
                         of the micropolygon that p spans, at least
                         MINFILTWIDTH
   fadeout(g, g_avg, featuresize, fwidth)
                         g faded to its average g_avg as the filter width
                         grows from 0.2 to 0.6 of the feature's size

   Sheen's own text, searched after the shader's folder and every -I, so a
   copy of the shader's own always wins; slc -nostdinc leaves it out
   (docs/dialect.md). */
#ifndef FILTERWIDTH_H
#define FILTERWIDTH_H 1

#ifndef MINFILTWIDTH
#define MINFILTWIDTH 1.0e-6
#endif

#define filterwidth(x) max(abs(Du(x) * du) + abs(Dv(x) * dv), MINFILTWIDTH)
#define filterwidthp(p) max(sqrt(area(p)), MINFILTWIDTH)
#define fadeout(g, g_avg, featuresize, fwidth) mix(g, g_avg, smoothstep(0.2, 0.6, (fwidth) / (featuresize)))

#endif
