/* A color stored into a point, vector or normal and the other way round,
   in an assignment, an initializer and a return: the components are
   copied, as Aqsis converts any triple to any other (its regression test
   Bug1629458 writes Ci = vector noise(P)). */
color tint(point p) { return p; }
surface tc(output varying color c1 = 0; output varying point p1 = 0)
{
    Ci = vector (0.25, 0.5, 0.75);
    c1 = tint(point (1, 2, 3));
    point q = Cs;
    p1 = q;
    normal n = color (4, 5, 6);
    c1 += color (n);
}
