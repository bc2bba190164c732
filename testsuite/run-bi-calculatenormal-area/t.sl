/* calculatenormal(P) on the unit square is along +z with length 1 (Du(P) ^ Dv(P));
   area(P) = du * dv; on a displaced P = (u, v, u*u) the normal is (-2u, 0, 1) */
surface t(output varying normal cn = 0, cnd = 0; output varying float ar = 0, ard = 0, nn = 0)
{
    cn = calculatenormal(P);
    ar = area(P);
    nn = length(normalize(cn));
    point Q = point(xcomp(P), ycomp(P), u * u);
    cnd = calculatenormal(Q);
    ard = area(Q);
}
