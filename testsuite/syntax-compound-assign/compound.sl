surface compound(float Kd = 1)
{
    float f = 1;
    color c = Cs;
    point p = P;
    float g, h;
    f += 2;
    f -= 0.5;
    f *= 3;
    f /= 2;
    c *= f;
    c += 0.1;
    c /= color (2, 2, 2);
    c -= 0.05;
    p += vector (0, 0, 1);
    g = h = f;
    g += h -= 1;
    Ci = c * g;
}
