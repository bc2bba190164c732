/* matte: an ideal diffuse (Lambertian) surface lit by the ambient and
 * diffuse light falling on it. */
surface
matte(
    float Ka = 1;
    float Kd = 1;)
{
    normal Nf = faceforward(normalize(N), I);

    Oi = Os;
    Ci = Os * Cs * (Ka * ambient() + Kd * diffuse(Nf));
}
