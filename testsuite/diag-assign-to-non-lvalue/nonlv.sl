surface nonlv()
{
    float f = 1;
    (f + 1) = 2;
    f + 1 += 3;
    Ci = f;
}
