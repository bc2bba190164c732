/* length normalize distance ptlined, xcomp/setxcomp, dot and cross, on varying vectors */
surface t(output varying float len = 0, dist = 0, pl = 0, dt = 0;
          output varying vector nv = 0, cr = 0; output varying point sc = 0)
{
    vector a = vector(u * 4 - 2, v * 3 - 1, u * v + 0.5);
    point q = point(u * 4 - 1, v * 4 - 2, 0.5);
    len = length(a);
    nv = normalize(a);
    dist = distance(P, q);
    pl = ptlined(point(0, 0, 1), point(1, 0.5, 1), q);   /* the query point is last */
    dt = a . vector(1, 2, 3);
    cr = a ^ vector(0.5, -1, 2);
    sc = q;
    setxcomp(sc, xcomp(q) * 2);
    setzcomp(sc, ycomp(q) + zcomp(q));
}
