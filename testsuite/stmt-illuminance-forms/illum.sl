surface illum(string cat = "spec")
{
    normal Nf = faceforward(normalize(N), I);
    color c = 0;
    illuminance(P)
        c += Cl;
    illuminance(P, Nf, PI / 2) {
        c += Cl * normalize(L) . Nf;
    }
    illuminance("diffuse", P)
        c += Cl;
    illuminance("-diffuse", P, Nf, PI / 4)
        c += Ol * Cl;
    illuminance(cat, P, Nf, PI) {
        float k = 0;
        lightsource("__nonspecular", k);
        c += (1 - k) * Cl;
    }
    Ci = c;
}
