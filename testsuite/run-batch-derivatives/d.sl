/* Derivatives on a flat batch (slrun --batch: the unit square's points with
 * no neighbours, and dPdu, dPdv, du, dv and the rates of s, t, I, Ps): the
 * derivative tiles give what the grid gives for what is linear in u and v,
 * and a forward difference, 2u + du, for u*u, where the grid's second-order
 * stencils give 2u exactly. */
surface d(output varying vector dPu = 0, dPv = 0; output varying float ar = 0, dsu = 0, dtv = 0, duu = 0;
          output varying normal nn = 0)
{
    dPu = Du(P);
    dPv = Dv(P);
    ar = area(P);
    nn = calculatenormal(P);
    dsu = Du(s);
    dtv = Dv(t);
    duu = Du(u * u);
    Ci = 0;
}
