surface locals()
{
    float f = 2;
    string str = "name";
    color c = 1;
    point p = P;
    vector v = I;
    normal n = N;
    matrix m = 1;
    uniform float uf = 3;
    varying color vc = Cs;
    float a, b = 4, c2;
    a = f + b;
    c2 = a;
    p = transform(m, p);
    Ci = c * vc * uf * c2 + color (xcomp(v), ycomp(n), zcomp(p));
    if (str == "name") Oi = Os;
}
