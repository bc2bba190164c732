/* trigonometry on varying inputs x = 8u - 4 in [-4, 4], y = 2v - 1 in [-1, 1] */
surface t(output varying float s1 = 0, c1 = 0, t1 = 0, as1 = 0, ac1 = 0, at1 = 0, at2 = 0,
          rd = 0, dg = 0)
{
    float x = 8 * u - 4;
    float y = 2 * v - 1;
    s1 = sin(x);
    c1 = cos(x);
    t1 = tan(x * 0.35);
    as1 = asin(y);
    ac1 = acos(y);
    at1 = atan(x);
    at2 = atan(y, x);
    rd = radians(x * 45);
    dg = degrees(y * PI);
}
