void split(color c; output float r, g, b)
{
    r = comp(c, 0);
    g = comp(c, 1);
    b = comp(c, 2);
}

float addto(output float acc; float x)
{
    acc += x;
    return acc;
}

surface outf()
{
    float r, g, b, arr[2] = {0, 0};
    split(Cs, r, g, b);
    float total = addto(arr[1], r);
    Ci = color (b, g, total);
}
