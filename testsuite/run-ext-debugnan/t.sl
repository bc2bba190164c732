/* --debugnan reports the first instruction that makes a NaN or an infinity,
   with its line; without it the run goes on quietly */
surface t(output varying float r = 0, w = 0)
{
    float big = 1e30 * (u + 1);
    r = big * 1000;                 /* finite: 1e33 */
    w = 1;
    if (u > 0.5)
        w = sin(big * big * big);   /* big^2 = 1e60 overflows: an infinity at line 9 */
    r = r + w;
}
