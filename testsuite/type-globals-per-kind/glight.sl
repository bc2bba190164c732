light glight()
{
    point q = Ps;
    illuminate(P)
        Cl = length(L) + xcomp(q);
    vector l = L;
}
