/* the same shader in --math precise and --math fast: every transcendental within
   the published bounds of docs/numerics/math.md against the exact value of the
   inputs the shader actually holds (printed as x, y, z, b) */
surface t(output varying float x = 0, y = 0, z = 0, b = 0,
          fsin = 0, fcos = 0, ftan = 0, fasin = 0, facos = 0, fatan = 0, fatan2 = 0,
          fexp = 0, flog = 0, flogb = 0, fpow = 0, fsqrt = 0, fisq = 0)
{
    x = (u * 2 - 1) * 10 + v * 0.37;          /* about [-10, 10.4] */
    y = v * 2 - 1 + u * 0.013;                /* about [-1, 1] */
    if (y > 1) y = 1;
    z = x * x * 1000 + 0.001;                 /* (0, 1.1e5] */
    b = y * 2 + 3.5;                          /* [1.5, 5.5] */
    fsin = sin(x);
    fcos = cos(x);
    ftan = tan(x * 0.15);
    fasin = asin(y);
    facos = acos(y);
    fatan = atan(x * 100);
    fatan2 = atan(y, x);
    fexp = exp(x * 8);
    flog = log(z);
    flogb = log(z, b);
    fpow = pow(z * 0.0001, y * 5);
    fsqrt = sqrt(z);
    fisq = inversesqrt(z);
}
