surface mops()
{
    matrix a = matrix "world" 1, b = 1;
    matrix c = a * b;
    matrix d = a / b;
    matrix e = 1 / a;
    float f = (c == d && e != a) ? 1 : 0;
    float g = comp(c, 1, 2) + determinant(d);
    setcomp(e, 0, 0, g);
    Ci = f + comp(e, 0, 0);
}
