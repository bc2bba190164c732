/* faceforward, reflect and refract (including total internal reflection) */
surface t(output varying vector ff = 0, ff3 = 0, ff2 = 0, rf = 0, rr = 0, tir = 0)
{
    vector Nn = normalize(vector(u - 0.5, v - 0.5, 1));
    vector In = normalize(vector(u * 2 - 1, 0.3, -1));
    ff = faceforward(Nn, In);                    /* the reference is Ng = (0,0,-1) in slrun */
    ff3 = faceforward(Nn, In, Nn);               /* I.Nref < 0: N; else -N */
    ff2 = faceforward(vector(1, 2, 3), vector(u - 0.5, 0, 0), vector(1, 0, 0));
    rf = reflect(In, Nn);
    rr = refract(In, Nn, 1 / 1.5);
    /* leaving a dense medium at a grazing angle: TIR for larger u */
    vector Ig = normalize(vector(u * 3, 0, -1));
    tir = refract(Ig, vector(0, 0, 1), 1.5);
}
