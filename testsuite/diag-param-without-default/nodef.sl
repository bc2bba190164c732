surface nodef(float Kd = 1; float Ks)
{
    Ci = Kd * Ks;
}
