surface dangle(float Kd = 1)
{
    uniform float k = 0;
    if (Kd > 0)
        if (s > 0.5)
            Ci = 1;
        else
            k = 1;
    Oi = k;
}
