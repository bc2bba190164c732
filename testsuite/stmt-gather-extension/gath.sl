surface gath(float samples = 16)
{
    color hitc = 0, sum = 0;
    float hits = 0;
    normal Nf = faceforward(normalize(N), I);
    gather("illuminance", P, Nf, PI / 2, samples, "surface:Ci", hitc) {
        sum += hitc;
        hits += 1;
    } else {
        sum += color (0.1, 0.1, 0.1);
    }
    gather("", P, Nf, PI / 4, 4)
        hits += 1;
    Ci = sum / max(hits, 1);
}
