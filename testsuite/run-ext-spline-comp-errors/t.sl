/* spline with a NaN value (as 0), an unknown basis (catmull-rom, one error per call);
   comp/setcomp with indices out of range (an error; comp gives 0, setcomp writes nothing) */
surface t(output varying float sn = 0, su = 0, cb = 0, mb = 0; output varying color cs = 0)
{
    float nan = (1e38 + u) * 10 - (1e38 + u) * 10;
    sn = spline(nan, 1, 3, 2, 5);                   /* value 0: the 2nd knot, 3 */
    su = spline("no-such-basis", u, 1, 3, 2, 5);    /* catmull-rom: 3 + ... */
    color c = color(1, 2, 3);
    cb = comp(c, u * 4 - 1);                        /* -1 and 3 out of range */
    cs = c;
    setcomp(cs, 3 + u, 9);
    mb = comp(matrix 1, 4, 0);
}
