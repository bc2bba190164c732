displacement bumps(float Km = 0.1; float freq = 4; string space = "shader")
{
    point Pshad = transform(space, P);
    float amp = Km * (noise(freq * Pshad) - 0.5) + 0.01 * float cellnoise(Pshad);
    P += amp * normalize(N);
    N = calculatenormal(P);
    vector d = vtransform("shader", "current", vector (1, 0, 0)) ^ vector(0, 1, 0);
    matrix M = rotate(matrix 1, radians(45), d) * translate(matrix 1, vector(1, 2, 3));
    P = transform(M, P);
    N += 0 * Du(P) + 0 * Dv(P) + 0 * Deriv(P, u);
}
