/* transform / vtransform / ntransform: "current" and "camera" are the same
   space in slrun (identity); with a matrix: points translate, vectors do not,
   normals use the inverse transpose; a projective matrix divides by w */
surface t(output varying point p1 = 0, p2 = 0, pm = 0, pw = 0, pf = 0;
          output varying vector v1 = 0, vm = 0; output varying normal n1 = 0, nm = 0)
{
    matrix m = matrix(2, 0, 0, 0,  0, 3, 0, 0,  0, 0, 4, 0,  1, 2, 3, 1);
    matrix proj = matrix(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 1,  0, 0, 0, 0);
    vector V = vector(u, -v, 2);
    normal Nq = normal(u + 1, v, -1);
    p1 = transform("camera", P);
    p2 = transform("current", "camera", P);
    v1 = vtransform("camera", "current", V);
    n1 = ntransform("camera", Nq);
    pm = transform(m, P);
    vm = vtransform(m, V);
    nm = ntransform(m, Nq);
    pw = transform(proj, P + vector(0, 0, u));      /* (x, y, z) / z */
    pf = transform("camera", m, P);                 /* from camera (= current), then m */
}
