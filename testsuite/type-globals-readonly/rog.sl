surface rog()
{
    Ng = N;
    I = vector 0;
    u = 1;
    E = point (0, 0, 0);
    Ci = 1;
}
