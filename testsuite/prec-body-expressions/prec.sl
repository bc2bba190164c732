surface prec()
{
    vector a = dPdu, b = dPdv, c = I, d = vector N;
    vector x = a*b^c*d;
    float y = -a.b;
    float z = a.b * 2 + c.d / 4;
    vector w = a + b ^ c - d;
    float t1 = s > 0.5 ? 1 : t > 0.5 ? 2 : 3;
    float t2 = s > 0.5 && t < 0.5 || !(u > v) ? 1 : 0;
    Ci = color (xcomp(x) + y + z + t1 + t2, ycomp(w), 0);
}
