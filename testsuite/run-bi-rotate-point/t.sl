/* rotate(Q, angle, P0, P1): radians, right-hand rule about P1 - P0, about the
   line through P0 (a point) */
surface t(output varying point r1 = 0, r2 = 0; output varying vector rv = 0)
{
    float ang = u * PI;                           /* 0 .. pi */
    r1 = rotate(P, ang, point(0, 0, 0), point(0, 0, 1));      /* about the z axis */
    r2 = rotate(P, ang * 0.5 + v, point(1, 1, 0), point(2, 3, 1));
    rv = rotate(vector(1, v, 0), ang, point(5, 5, 5), point(5, 6, 5)); /* a vector: direction only */
}
