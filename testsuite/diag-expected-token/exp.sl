surface exp(float Kd = 1)
{
    float a = (Kd + 1;
    Ci = a
    Oi = 1;
}
