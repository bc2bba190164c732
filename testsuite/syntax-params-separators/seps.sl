surface seps(float a = 1, b = 2; color c = 1, d = 0; float e = 5;)
{
    Ci = c * a + d * b * e;
}
