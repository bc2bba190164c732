/* (the shader of run-ext-math-domain, run here in --math fast) */
/* out-of-domain arguments (docs/numerics/math.md, Extremes): one input pair per point */
surface domain(output varying float p = 0, sq = 0, isq = 0, lg = 0, lb = 0, as = 0, ac = 0, at2 = 0)
{
    float px[9] = {-8, -8, -2, 0, 0, 0, 2, 1e30, 2};
    float py[9] = {1/3, -0.5, 2, 0, -1, 2, 0.5, 2, -3};
    float x[9] = {-4, -0, 0, -1, 1e-40, 4, 1, 2, 0.25};
    float b[9] = {2, 1, 1, 0, 0, -2, 10, 0.5, 4};
    float a[9] = {1.0000001, -1.0000001, -2, 2, 0.5, -0.5, 1, -1, 0};
    float ax[9] = {0, -0, -1, 0, 0, -1, 1e-30, 0, 1};
    float ay[9] = {0, 0, 0, 1, -1, 1e-30, 1e30, -1, -0};   /* (the 5th differs from run-ext-math-domain: -1 for 1, an axis, not an ordinary value) */
    float i = u * 8;
    p = pow(px[i], py[i]);
    sq = sqrt(x[i]);
    isq = inversesqrt(x[i]);
    lg = log(x[i]);
    lb = log(x[i] + 1, b[i]);
    as = asin(a[i]);
    ac = acos(a[i]);
    at2 = atan(ay[i], ax[i]);
}
