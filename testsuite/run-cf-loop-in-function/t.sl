/* a function with a varying loop, a break and an early return, called only
   under a varying if and from inside another varying loop */
float steps(float x0; output float trace)
{
    float n = 0, x = x0;
    while (x > 1) {
        if (mod(x, 2) == 1 && x > 50) {
            trace += 1000;
            return -n;              /* early return out of the loop */
        }
        if (mod(x, 2) == 0)
            x = x / 2;
        else
            x = 3 * x + 1;
        n += 1;
        if (n >= 12)
            break;
    }
    trace += 1;
    return n;
}
surface t(output varying float r = -5; output varying float tr = 0; output varying float tot = 0)
{
    float start = floor(u * 30) + 1;
    if (v > 0.4)
        r = steps(start, tr);
    float k;
    for (k = 0; k < 2 + v * 2; k += 1)
        tot += steps(start + k, tr);
}
