displacement gdisp()
{
    P += N * 0.1;
    N = calculatenormal(P);
    Ci = 1;
}
