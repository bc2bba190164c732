surface pmp(vector d = point (1, 2, 3) - point (0, 0, 1); point q = point (1, 1, 1) + vector (1, 2, 3))
{
    vector v = P - point (0, 0, 0);
    point p = P + v;
    vector w = v + vector (1, 0, 0);
    normal n = N + vector (0, 1, 0);
    float dd = v . N;
    vector x = N ^ v;
    Ci = length(p - P) + xcomp(w + n + x) + dd;
}
