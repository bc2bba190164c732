surface dym(float Kd = 1; float roughness = 0.1)
{
    float r = rougness * 2;
    Ci = Kdd * r;
}
