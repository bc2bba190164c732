float bump1(float x)
{
    x = x + 1;
    return x;
}

surface infml()
{
    Ci = bump1(s);
}
