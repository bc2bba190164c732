surface arrlocal(float scale = 1)
{
    float k[4] = {1, 2, 3, 4};
    color cs[2];
    uniform float u4[2] = {scale, 2 * scale};
    float i;
    cs[0] = Cs;
    cs[1] = 1 - Cs;
    for (i = 0; i < 4; i += 1) {
        k[i] *= 2;
        k[i] += i;
    }
    Ci = cs[0] * k[0] + cs[1] * k[s * 3] + u4[1];
}
