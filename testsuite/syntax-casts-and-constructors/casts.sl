surface casts(float h = 0.3, sat = 0.5, val = 1)
{
    point p0 = point "shader" (0, 0, 0);
    point p1 = point "world" (s, t, 0);
    vector v1 = vector "object" (1, 0, 0);
    normal n1 = normal "camera" (0, 1, 0);
    color c1 = color "hsv" (h, sat, val);
    color c2 = color "hsl" (h, sat, val);
    color c3 = color "xyz" (0.3, 0.3, 0.3);
    color c4 = color "YIQ" (0.5, 0.1, 0.1);
    matrix m1 = matrix "world" 1;
    matrix m2 = matrix "shader" (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    matrix m3 = matrix (s, 0, 0, 0, 0, t, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    color c5 = color P;
    vector v2 = vector p1;
    normal n2 = normal v1;
    float f = float 2;
    point p3 = transform(m1 * m2 / m3, p0 + v2 + n2);
    Ci = c1 + c2 + c3 + c4 + color (xcomp(p3), ycomp(v2), f) + c5 + color n1;
}
