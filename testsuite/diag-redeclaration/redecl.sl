surface redecl(float Kd = 1; float Kd = 2)
{
    float x = 1;
    float x = 2;
    color y;
    {
        float y = 3;
        Ci = y;
    }
    Ci += x;
}
