/* cellnoise is constant on each integer cell (floor of each coordinate),
   in [0, 1), and equals the reference of docs/numerics/noise.md */
surface t(output varying float c1 = 0, c2 = 0, c3 = 0, same = 0, inrange = 0;
          output varying color cc = 0)
{
    float x = u * 3 - 1.5;            /* -1.5 .. 1.5 in steps of 0.1875 */
    float y = v * 2;
    c1 = cellnoise(x);
    c2 = cellnoise(x, y);
    c3 = cellnoise(point(x, y, -0.5));
    cc = color cellnoise(point(y, x, 2.25));
    /* the same cell seen from another point of it */
    same = (cellnoise(floor(x) + 0.999) == c1 && cellnoise(floor(x), floor(y) + 0.5) == c2) ? 1 : 0;
    inrange = (c3 >= 0 && c3 < 1) ? 1 : 0;
}
