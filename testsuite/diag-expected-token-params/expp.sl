surface expp(float Kd = 1 float Ks = 2)
{
    Ci = Kd;
}
