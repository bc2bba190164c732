/* pow exp sqrt inversesqrt log log(x, base) on x = 0.25 + 4u in [0.25, 4.25] */
surface t(output varying float p = 0, e = 0, sq = 0, isq = 0, l = 0, lb = 0, l10 = 0)
{
    float x = 0.25 + 4 * u;
    float y = 4 * v - 2;
    p = pow(x, y);
    e = exp(y * 3);
    sq = sqrt(x);
    isq = inversesqrt(x);
    l = log(x);
    lb = log(x, 2);
    l10 = log(x * 8, x + 1);
}
