/* mod abs sign floor ceil round on x = 6u - 3 (halves included), mod with negative a */
surface t(output varying float m = 0, m2 = 0, a = 0, sg = 0, fl = 0, ce = 0, ro = 0)
{
    float x = 6 * u - 3;
    m = mod(x, 1.25);
    m2 = mod(x * 7, 4);
    a = abs(x);
    sg = sign(x);
    fl = floor(x);
    ce = ceil(x);
    ro = round(x);
}
