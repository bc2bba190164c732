/* the loop condition is uniform (a uniform parameter bound), the break is varying */
surface t(uniform float n = 8; output varying float k = 0; output varying float iters = 0)
{
    float i;
    for (i = 0; i < n; i += 1) {
        iters += 1;
        if (i >= u * 6)
            break;
        k += 2;
    }
}
