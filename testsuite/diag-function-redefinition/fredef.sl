float f(float x) { return x; }
float f(float y) { return y * 2; }

surface fredef()
{
    Ci = f(1);
}
