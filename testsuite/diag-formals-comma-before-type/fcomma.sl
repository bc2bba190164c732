float weigh(color c, float k)
{
    return k;
}

surface fcomma()
{
    Ci = weigh(Cs, 1);
}
