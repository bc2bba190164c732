surface velvet2(float Ka = 1, Kd = .5, Ks = .5; float backscatter = 0.1, edginess = 10;
                color sheen = .25; string category = "-shadow")
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color shiny = 0;
    illuminance(category, P, Nf, PI / 2) {
        vector Ln = normalize(L);
        float cosine = max(Ln . V, 0);
        shiny += pow(cosine, 1.0 / 0.1) / (Ln . Nf) * Cl * backscatter;
        cosine = max(Nf . V, 0);
        float sine = sqrt(1.0 - cosine * cosine);
        shiny += pow(sine, edginess) * (Ln . Nf) * Cl * sheen;
    }
    illuminance(P) { shiny += Cl * 0; }
    Oi = Os;
    Ci = Os * (Ka * ambient() + Kd * diffuse(Nf)) * Cs + shiny;
}
