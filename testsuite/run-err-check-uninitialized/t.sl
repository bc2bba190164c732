/* x is assigned only where u > 0.5; reading it elsewhere is reported
   by --check-uninitialized (and silently reads 0 without it) */
surface t(output varying float r = 0; output varying float ok = 0)
{
    float x;
    float y = 3;
    if (u > 0.5)
        x = 1;
    ok = y * 2;
    r = x + 1;
}
