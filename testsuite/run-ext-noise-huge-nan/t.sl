/* noise at 1e30, inf (clamped to the lattice plane 2^24) and NaN (taken as 0):
   never NaN, and the same values as at those planes; cellnoise of NaN is cell 0 */
surface t(output varying float a = 0, b = 0, c = 0, d = 0, e = 0, f = 0, g = 0, h = 0)
{
    float inf = (1e38 + u) * 10;
    float nan = inf - inf;
    float y = 0.25 + u * 0.5;
    a = noise(1e30 * (u + 1));                     /* a lattice plane: 0.5 */
    b = noise(1e30, y) - noise(16777216, y);       /* same plane: 0 */
    c = noise(point(-inf, y, 0.5)) - noise(point(-16777216, y, 0.5));
    d = noise(nan);                                /* as noise(0) = 0.5 */
    e = noise(nan, y) - noise(0, y);
    f = cellnoise(nan) - cellnoise(0.5);
    g = noise(point(y, 8388608.5, y * 3));          /* 2^23 + 0.5 is not a float: a plane */
    h = noise(point(y, 8388608, y * 3)) - g;
}
