float sum(float a[]; float n)
{
    float total = 0, i;
    for (i = 0; i < n; i += 1)
        total += a[i];
    return total;
}

float first3(float b[3])
{
    return b[0];
}

void fill(output float dst[]; float n; float value)
{
    float i;
    for (i = 0; i < n; i += 1)
        dst[i] = value;
}

surface arrfunc(float w[3] = {1, 2, 3})
{
    float local[3];
    fill(local, 3, 0.5);
    Ci = sum(w, 3) + first3(local) + sum(local, 3);
}
