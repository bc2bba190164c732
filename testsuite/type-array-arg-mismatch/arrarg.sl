float sum(float a[]; float n)
{
    return a[0] * n;
}

surface arrarg()
{
    float x = 1;
    Ci = sum(x, 1);
}
