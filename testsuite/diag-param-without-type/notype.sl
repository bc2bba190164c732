surface notype(float Kd = 1, roughness = 0.1; Ks = 0.5)
{
    Ci = Kd * Ks;
}
