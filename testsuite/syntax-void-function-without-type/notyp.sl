setone(output float x)
{
    x = 1;
}

surface notyp()
{
    float f = 0;
    setone(f);
    Ci = f;
}
