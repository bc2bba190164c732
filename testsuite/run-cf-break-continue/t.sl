/* break and continue taken by some points only */
surface t(output varying float sum = 0; output varying float last = -1; output varying float w = 0)
{
    float i;
    for (i = 0; i < 20; i += 1) {
        if (mod(i, 3) == 1)
            continue;             /* skip 1, 4, 7, ... */
        if (i > v * 12)
            break;                /* per-point exit */
        sum += i;
        last = i;
    }
    /* while with continue: the step happens before the continue */
    i = 0;
    while (i < 10) {
        i += 1;
        if (i < u * 10)
            continue;
        w += 1;
    }
}
