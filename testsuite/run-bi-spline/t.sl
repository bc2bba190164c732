/* spline with every basis on value = u (17 points, segment ends included),
   float knots and color knots (the array form: run-bi-spline-array) */
surface t(output varying float cr = 0, bs = 0, bz = 0, he = 0, li = 0, clo = 0;
          output varying color cc = 0, cb = 0)
{
    float x = u;
    cr = spline(x, 1, 3, 2, 5, 4, 0, 2);
    bs = spline("bspline", x, 1, 3, 2, 5, 4, 0, 2);
    bz = spline("bezier", x, 1, 3, 2, 5, 4, 0, 2);
    he = spline("hermite", x, 1, 3, 2, -1, 4, 0.5);
    li = spline("linear", x, 1, 3, 2, 5, 4, 0, 2);
    clo = spline(x * 3 - 1, 1, 3, 2, 5, 4, 0, 2);      /* clamped below 0 and above 1 */
    cc = spline(x, color(0, 1, 2), color(1, 0, 0), color(0, 1, 0), color(0, 0, 1), color(3, 2, 1));
    cb = spline("bezier", x, color(0, 0, 0), color(1, 2, 3), color(2, 0, 1), color(4, 4, 4));
}
