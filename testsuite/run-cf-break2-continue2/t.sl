/* break 2 / continue 2 from an inner loop, taken by some points only */
surface t(output varying float a = 0; output varying float b = 0; output varying float c = 0)
{
    float i, j;
    for (i = 0; i < 5; i += 1) {
        for (j = 0; j < 5; j += 1) {
            if (i * 5 + j >= u * 20)
                break 2;          /* leaves both loops */
            a += 1;
        }
    }
    for (i = 0; i < 4; i += 1) {
        for (j = 0; j < 4; j += 1) {
            if (j > v * 3)
                continue 2;       /* next i */
            b += 1;
        }
        c += 1;                   /* reached only when the inner loop ran out */
    }
}
