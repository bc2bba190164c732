surface unk()
{
    Ci = frobnicate(1, 2);
    Oi = normalise(N);
}
