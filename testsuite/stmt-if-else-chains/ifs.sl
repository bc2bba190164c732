surface ifs(float Kd = 1)
{
    color c = 0;
    if (s < 0.25)
        c = 1;
    else if (s < 0.5)
        c = 0.5;
    else if (s < 0.75) {
        c = 0.25;
    } else
        c = 0;
    if (Kd > 0) { }
    if (t > 0.5) c *= 2;
    Ci = c;
}
