void setit(output float x)
{
    x = 1;
}

surface outarg(float Kd = 1)
{
    float f = 0;
    setit(f + 1);
    setit(2);
    Ci = f;
}
