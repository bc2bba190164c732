volume gvol()
{
    Ci = Ci * exp(-length(I));
    Oi = Oi + ncomps;
    float x = s;
}
