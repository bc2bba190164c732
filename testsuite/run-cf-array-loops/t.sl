/* arrays with varying indices in varying loops: a per-point histogram and a
   bubble sort whose swaps differ per point */
surface t(output varying float h0 = 0, h1 = 0, h2 = 0, s0 = 0, s1 = 0, s2 = 0, s3 = 0, swaps = 0)
{
    float h[3] = {0, 0, 0};
    float i, j;
    for (i = 0; i < 1 + u * 8; i += 1)
        h[mod(i * (v * 2 + 1), 3)] += 1;
    h0 = h[0]; h1 = h[1]; h2 = h[2];
    float a[4] = {3, 1, 2, 0};
    a[0] = u * 4; a[3] = v * 3;
    for (i = 0; i < 3; i += 1)
        for (j = 0; j < 3 - i; j += 1)
            if (a[j] > a[j + 1]) {
                float tmp = a[j];
                a[j] = a[j + 1];
                a[j + 1] = tmp;
                swaps += 1;
            }
    s0 = a[0]; s1 = a[1]; s2 = a[2]; s3 = a[3];
}
