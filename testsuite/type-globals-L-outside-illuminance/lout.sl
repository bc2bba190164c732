surface lout()
{
    vector l = L;
    color c = Cl;
    illuminance(P) {
        c += Cl * normalize(L) . N;
    }
    Ci = c + Ol;
}
