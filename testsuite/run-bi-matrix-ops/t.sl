/* determinant, translate / rotate / scale of matrices (the new transform acts
   first), matrix product and 1/m */
surface t(output varying float det = 0, det2 = 0; output varying matrix mt = 1, mr = 1, ms = 1, inv = 1;
          output varying point pt = 0, pr = 0)
{
    matrix m = matrix(2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1);
    matrix a = matrix(1, u, 0, 0,  v, 2, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1) * m;
    det = determinant(a);                   /* (2 - u v) * 24 */
    det2 = determinant(matrix(1, 2, 3, 4,  5, 6, 7, 8,  2, 6, 4, 8,  3, 1, 1, 2));
    mt = translate(m, vector(u, v, 1));
    mr = rotate(m, u * PI / 2, vector(0, 0, 1));
    ms = scale(m, point(1, 2, u + 1));
    inv = 1 / a;
    pt = transform(mt, P);                  /* = transform(m, P + t) */
    pr = transform(rotate(matrix 1, PI / 2, vector(1, 0, 0)), P);  /* y -> z, z -> -y */
}
