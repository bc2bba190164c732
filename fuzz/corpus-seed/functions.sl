/* File-scope and nested functions, output formals, recursion-free calls. */
float bias(float b, x) { return pow(x, log(b) / log(0.5)); }
float gain(float g; float x)
{
    return x < 0.5 ? bias(1 - g, 2 * x) / 2 : 1 - bias(1 - g, 2 - 2 * x) / 2;
}
void split(color c; output float r, g, b) { r = comp(c, 0); g = comp(c, 1); b = comp(c, 2); }

surface functions(float g = 0.3)
{
    float sqr(float x) { return x * x; }
    float r, gr, b;
    split(Cs, r, gr, b);
    Ci = color(sqr(gain(g, r)), gain(g, gr), bias(g, b));
    Oi = Os;
}
