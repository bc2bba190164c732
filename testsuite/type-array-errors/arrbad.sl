surface arrbad()
{
    float a[3] = {1, 2, 3};
    float b[3];
    float x = 1;
    float z[0];
    b = a;
    x[1] = 2;
    float c[2] = {1, 2, 3};
    Ci = a;
}
