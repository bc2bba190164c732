surface shiny2(float Kr = 1; string envname = ""; float samples = 4)
{
    normal Nf = faceforward(normalize(N), I);
    vector R = reflect(normalize(I), Nf);
    color refl = 0;
    if (envname != "")
        refl = color environment(envname, vtransform("world", R), "blur", 0.1, "samples", samples);
    else if (raylevel() < 2 && !isshadowray())
        refl = trace(P, R);
    float occ = occlusion(P, Nf, samples);
    float fr, kt;
    vector Rf, Tf;
    fresnel(normalize(I), Nf, 1 / 1.5, fr, kt, Rf, Tf);
    Ci = Kr * fr * refl * (1 - occ) + Cs * filterstep(0.5, s) * area(P);
    Oi = Os;
}
