/* shinymetal: metal that also mirrors its surroundings, looked up in the
 * environment map texturename along the world-space reflection direction. */
surface
shinymetal(
    float Ka = 1;
    float Ks = 1;
    float Kr = 1;
    float roughness = .1;
    string texturename = "";)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    color Cr = 0;

    if (texturename != "") {
        vector R = vtransform("world", reflect(I, Nf));
        Cr = color environment(texturename, R);
    }

    Oi = Os;
    Ci = Os * Cs * (Ka * ambient() + Ks * specular(Nf, V, roughness) + Kr * Cr);
}
