float twice(float x) { return 2 * x; }
light lt(output uniform float u = 0) { u = s; Ci = 1; }
surface types(float a[2] = {1, 2, 3}; uniform float u = 1)
{
    point p = "string";
    string s2 = 1 + "x";
    matrix m = (1, 2, 3);
    float f = twice(p, p);
    uniform float v;
    if (s > 0.5) v = 1;
    illuminate(P) { Cl = 1; }
    a[5] = 1;
    u[0] = 2;
    Cl = 0;
    extern float nothere;
    Ci = f;
}
surface second() {}
