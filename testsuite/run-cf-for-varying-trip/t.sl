/* a for loop with a per-point bound, and a second loop whose body is
   itself a varying-length loop (triangular numbers) */
surface t(output varying float f = 0; output varying float tri = 0)
{
    float i, j;
    f = 1;
    for (i = 1; i <= floor(u * 6); i += 1)
        f *= i;                       /* factorial of floor(6u) */
    for (i = 0; i < v * 4; i += 1)
        for (j = 0; j <= i; j += 1)
            tri += 1;
}
