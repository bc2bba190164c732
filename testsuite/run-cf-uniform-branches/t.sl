/* uniform variables assigned in uniform branches and loops: printed once */
surface t(uniform float mode = 2; output uniform float k = 0; output uniform float tot = 0;
          output varying float r = 0)
{
    uniform float i;
    if (mode > 1) {
        k = 7;
        if (mode > 5)
            k = 70;
        else
            k += 1;
    } else
        k = -1;
    for (i = 0; i < mode * 3; i += 1)
        tot += i;
    uniform float j = 0;
    while (j < 4) {
        j += 1;
        if (j == 2) continue;
        if (j == 4) break;
        tot += 100;
    }
    /* a varying branch reading the uniforms */
    if (u > 0.5)
        r = k + tot;
    else
        r = -k;
}
