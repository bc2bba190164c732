/* geometry extremes (docs/numerics/geometry.md): faceforward with zero I,
   refract of a zero I, fresnel at normal incidence and with eta 0, ptlined
   with P0 == P1 and Q beyond an end, rotate about a degenerate axis,
   ntransform by a singular matrix, determinant of a singular matrix */
surface t(output varying vector ff = 0, ffz = 0, rz = 0, rz2 = 0, rot = 0; output varying normal nt = 0;
          output varying float kr = 0, kt = 0, kr0 = 0, kt0 = 0, pl = 0, pl2 = 0, det = 0)
{
    vector n = vector(0, 0, 1);
    ff = faceforward(n, vector(0, 0, 0), n);            /* I zero: N */
    ffz = faceforward(vector(0, 0, 0), vector(u, 1, -1), n);   /* N zero: 0 */
    rz = refract(vector(0, 0, 0), n, 0.5);               /* -sqrt(1 - eta^2) N */
    rz2 = refract(vector(0, 0, 0), n, 2);                /* eta > 1: (0,0,0) */
    float eta = 1.5 + u;
    fresnel(vector(0, 0, -1), n, eta, kr, kt);           /* ((eta-1)/(eta+1))^2 */
    fresnel(vector(0, 0, -1), n, 0, kr0, kt0);           /* 1, 0 */
    pl = ptlined(point(1, 1, 1), point(1, 1, 1), P);     /* distance(P, P0) */
    pl2 = ptlined(point(0, 0, 1), point(0.5, 0, 1), P);  /* beyond P1 for u > 0.5 */
    rot = rotate(P, 1.2, point(2, 2, 2), point(2, 2, 2));   /* P unchanged */
    nt = ntransform(matrix(1, 0, 0, 0,  0, 0, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1), normal(u, v, 1));
    det = determinant(matrix(1, 2, 3, u,  2, 4, 6, 2 * u,  0, 1, 0, 0,  0, 0, 0, 1));
}
