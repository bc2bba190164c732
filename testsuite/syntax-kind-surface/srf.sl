surface srf(float Kd = 1)
{
    Oi = Os;
    Ci = Os * Cs * Kd * diffuse(faceforward(normalize(N), I));
}
