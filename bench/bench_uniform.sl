/* All work uniform: bench_arith's 50 operations on uniform values, written
   to a uniform output parameter. Nothing is per point, so a run must cost
   the same on a 1-point and a 65536-point grid. */
surface bench_uniform(float a = 0.25, b = 0.5; output uniform float result = 0)
{
    uniform float x = a, y = b;
    x = x * y + 0.5; y = y * 0.75 - x / 8.0;
    x = x * y + 0.31; y = y * 0.81 - x / 7.0;
    x = x * y + 0.27; y = y * 0.77 - x / 9.0;
    x = x * y + 0.43; y = y * 0.69 - x / 6.5;
    x = x * y + 0.38; y = y * 0.83 - x / 7.5;
    x = x * y + 0.22; y = y * 0.79 - x / 8.5;
    x = x * y + 0.47; y = y * 0.71 - x / 6.0;
    x = x * y + 0.35; y = y * 0.87 - x / 9.5;
    x = x * y + 0.29; y = y * 0.73 - x / 5.5;
    x = x * y + 0.41; y = y * 0.85 - x / 10.0;
    result = x * y;
}
