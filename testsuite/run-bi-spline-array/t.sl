/* the array form of spline: float knots from a local array, two bases,
   plus a value outside [0, 1] (clamped) */
surface t(output varying float arr = 0, bsa = 0, chi = 0; output varying color carr = 0)
{
    float k[6] = {0, 1, 4, 2, 8, 3};
    arr = spline(u, k);
    bsa = spline("bspline", u, k);
    chi = spline("catmull-rom", 2 - u * 3, k);
    color c[4] = {color(0, 1, 2), color(1, 0, 0), color(0, 1, 0), color(3, 2, 1)};
    carr = spline(u, c);
}
