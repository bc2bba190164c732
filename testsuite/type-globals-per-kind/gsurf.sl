surface gsurf()
{
    Ci = Cs * Os + color (xcomp(dPdtime), u + v + du + dv, s + t + time + dtime + ncomps);
    N = Ng;
    P = P + E;
    Oi = alpha;
}
