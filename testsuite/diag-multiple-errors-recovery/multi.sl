surface multi(float Kd = 1)
{
    float a = undefinedthing + 1;
    float b = a +;
    color c = Cs + P;
    float d = a * b;
    float e = 1
    Ci = Kd * c * d * e * alsoundefined;
}
