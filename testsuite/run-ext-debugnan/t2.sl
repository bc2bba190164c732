/* out-of-domain math gives limits, not NaN; here exp(100) overflows to inf
   at u = 1 (line 5, reported first) and inf - inf then makes the NaN */
surface t2(output varying float r = 0)
{
    float x = exp(100 * u);
    r = x - x;
}
