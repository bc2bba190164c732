surface promo(color c = 0.5; point p = 1; vector v = -2; normal n = 3; color sum = 1 + color (1, 2, 3))
{
    color a = Cs + 1;
    point b = P * 2;
    vector d = 0.5 * I;
    normal e = N / 2;
    Ci = a * c + 1 - xcomp(b + d + e);
}
