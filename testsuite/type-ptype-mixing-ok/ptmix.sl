surface ptmix()
{
    point p = P + N;
    vector v = N - I;
    normal n = normalize(N) + normalize(dPdu);
    float d = N . I + p . v;
    vector c = P ^ N;
    point q = P;
    q = v;
    v = n;
    n = q;
    Ci = d + xcomp(c + p + v + n);
}
