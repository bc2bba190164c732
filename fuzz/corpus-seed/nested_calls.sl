/* Values returned through nested calls, read under varying conditions:
 * chains of copies for the optimizer's differential check to mutate. */
float f(float x) { return x * 2; }
float g(float x) { float y = f(x); return y; }
color h(float x) { color c = color(g(x), x, 1); if (x > 0.5) return c; return c * 0.5; }
surface nested(float k = 1)
{
    float a = g(s) * k;
    color b = h(t);
    Ci = 0;
    if (t > 0.3)
        Ci = a + b;
    else if (s > 0.5)
        Ci = b;
}
