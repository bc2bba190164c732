/* pnoise repeats with its (rounded) period, and matches the reference of
   docs/numerics/noise.md with periods */
surface t(output varying float p1 = 0, d1 = 0, p2 = 0, d2 = 0, p3 = 0, d3 = 0, pr = 0)
{
    float x = u * 6 - 3 + 0.3, y = v * 2 + 0.45;
    p1 = pnoise(x, 4);
    d1 = pnoise(x + 4, 4) - p1;                 /* 0 */
    p2 = pnoise(x, y, 3, 5);
    d2 = pnoise(x - 3, y + 10, 3, 5) - p2;      /* 0 */
    p3 = pnoise(point(x, y, 0.7), point(2, 3, 4));
    d3 = pnoise(point(x + 2, y - 3, 4.7), point(2, 3, 4)) - p3;
    pr = pnoise(x, 4.6) - pnoise(x, 5);         /* 4.6 rounds to 5: 0 */
}
