/* Du / Dv of u, v, u*u, u*v, and of a colour and P; Deriv(u*u, u).  The
   second-order stencils are exact for quadratics, at the edges too */
surface t(output varying float duu = 0, dvu = 0, duv = 0, dvv = 0, duuu = 0, dvuv = 0, der = 0,
          unif = 0; output varying color dc = 0; output varying vector dup = 0, dvp = 0)
{
    duu = Du(u);
    dvu = Dv(u);
    duv = Du(v);
    dvv = Dv(v);
    duuu = Du(u * u);              /* 2u */
    dvuv = Dv(u * v + v * v);      /* u + 2v */
    der = Deriv(u * u, u);         /* 2u: the Dv term has Dv(u) = 0 and counts as 0 */
    uniform float k = 3;
    unif = Du(k);                  /* uniform operand: 0 */
    dc = Du(color(u, u * u, 1 - 3 * u));
    dup = Du(P);
    dvp = Dv(P);
}
