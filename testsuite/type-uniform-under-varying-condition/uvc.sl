surface uvc(float Kd = 1)
{
    uniform float k = 0;
    uniform float i;
    if (s > 0.5)
        k = 1;
    if (Kd > 0)
        k = 2;
    while (t > 0.5) {
        k += 1;
    }
    for (i = 0; i < 3; i += 1)
        k += 1;
    Ci = k;
}
