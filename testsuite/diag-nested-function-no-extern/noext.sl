surface noext(float Kd = 0.8)
{
    float shade()
    {
        return Kd * 2;
    }
    Ci = shade();
}
