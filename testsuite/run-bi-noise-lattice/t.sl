/* noise is exactly 0.5 at integer lattice points (1-D to 4-D, float and color);
   off the lattice it matches the double-precision reference of docs/numerics/noise.md */
surface t(output varying float n1 = 0, n2 = 0, n3 = 0, n4 = 0; output varying color nc = 0;
          output varying float o1 = 0, o2 = 0, o3 = 0, o4 = 0; output varying color oc = 0)
{
    float x = u * 8 - 4;        /* integers -4 .. 4 on a 9-point row */
    float y = v * 2 - 1;        /* -1, 0, 1 */
    n1 = noise(x);
    n2 = noise(x, y);
    n3 = noise(point(x, y, 3));
    n4 = noise(point(x, -2, y), 5);
    nc = color noise(point(y, x, 7));
    /* off the lattice: quarter and eighth offsets */
    float a = x + 0.25, b = y + 0.375;
    o1 = noise(a);
    o2 = noise(a, b);
    o3 = noise(point(a, b, 0.625));
    o4 = noise(point(b, a, 1.5), -0.75);
    oc = color noise(point(a, 0.125, b));
}
