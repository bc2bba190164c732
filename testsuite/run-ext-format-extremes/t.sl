/* format of NaN, infinities, huge and tiny values, %d truncation, and mismatched
   codes (docs/numerics/string.md, Extremes) */
surface t()
{
    uniform float inf = 1e38 * 10;
    uniform float nan = inf - inf;
    printf("[%f] [%f] [%+f] [%5d] [%-5g] [%d]\n", nan, -inf, inf, inf, nan, -inf);
    printf("[%d] [%d] [%d] [%d] [%i]\n", 2.9, -2.9, -0.5, 1e30, 16777217);
    printf("[%f] [%f] [%e] [%.1f]\n", 1e30, 1e-30, 1e-30, -0.0 * 1);
    printf("[%p] [%.2p] [%5.1c]\n", 1, point(1, 2, 3), color(1, 2.25, -3));
    printf("[%s] [%f]\n", 2, "text");
}
