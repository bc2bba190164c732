/* The language's own noise at the points noises.sl's functions combine: the
   ingredients from which noises.py computes what they must give. */
surface parts(output varying float n0 = 0, n1 = 0, n2 = 0, n3 = 0, nxy = 0, nvl = 0, area0 = 0;
              output varying vector v0 = 0, v1 = 0, v2 = 0, v3 = 0)
{
    point p = point(0.9 * u + 0.3, 0.7 * v + 0.1, 0.77);
    n0 = noise(p);
    n1 = noise(2 * p);
    n2 = noise(4 * p);
    n3 = noise(8 * p);
    nxy = noise(4 * u, 4 * v);
    v0 = vector noise(p);
    v1 = vector noise(2 * p);
    v2 = vector noise(4 * p);
    v3 = vector noise(8 * p);
    /* VLNoise(p, 1.5): noise at p moved by 1.5 (2 vector noise(p) - 1) */
    nvl = noise(p + 1.5 * (2 * v0 - 1));
}
