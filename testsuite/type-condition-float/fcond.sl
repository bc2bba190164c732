surface fcond(float Kd = 1)
{
    if (Kd)
        Ci = 1;
}
