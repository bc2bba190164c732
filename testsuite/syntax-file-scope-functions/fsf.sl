float sqr(float x)
{
    return x * x;
}

color tinted(color c; float k)
{
    return c * k;
}

point midpoint(point a, b)
{
    return (a + b) / 2;
}

void nothing()
{
}

surface fsf(float k = 0.5)
{
    nothing();
    point m = midpoint(P, point (0, 0, 0));
    Ci = tinted(Cs, sqr(k)) * xcomp(m);
}
