/* normals.h -- shadingnormal(n): the shading normal, normalized, made to
   face the viewer where both sides of a surface are shaded (Sides 2) or the
   point is shaded for a ray (depth above 0); with Sides 1 on a camera grid
   it keeps the surface's own orientation, so that a grid whose points face
   both ways is shaded on the side it was modelled.

   PRMan puts a header of this name, with this function, on its shader
   compiler's include path, and its area lights and indirect shaders include
   it; shaders written for PRMan include it without shipping it
   (docs/dialect.md, "Headers on Sheen's include path"). This one is Sheen's
   own text. */
#ifndef SHEEN_NORMALS_H
#define SHEEN_NORMALS_H 1

normal shadingnormal(normal n)
{
    extern vector I;
    normal nn = normalize(n);
    uniform float sides = 2;
    uniform float depth = 0;
    attribute("Sides", sides);
    rayinfo("depth", depth);
    if (sides == 2 || depth > 0)
        nn = faceforward(nn, I, nn);
    return nn;
}

#endif
