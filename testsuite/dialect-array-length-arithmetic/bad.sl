surface bad(float n = 2)
{
    float a[2 - 2];
    float b[n + 1];
    Ci = a[0] + b[0];
}
