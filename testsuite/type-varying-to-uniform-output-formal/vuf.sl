void setu(output uniform float x)
{
    x = 1;
}

surface vuf()
{
    float k = s;
    setu(k);
    Ci = k;
}
