/* only finite values, out-of-domain arguments included: nothing to report */
surface t3(output varying float r = 0)
{
    r = sqrt(-u) + acos(1 + u) + 1 / (u - u) + inversesqrt(u + 1);   /* 1, 0.707106769 */
}
