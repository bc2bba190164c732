float twoargs(float a, b)
{
    return a + b;
}

surface argc()
{
    float x = twoargs(1, 2, 3);
    float y = twoargs(1);
    float z = sqrt();
    Ci = x + y + z;
}
