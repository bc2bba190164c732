/* A surface with every kind of parameter default. */
surface plastic_params(
    float Ka = 1, Kd = .5, Ks = .5, roughness = .1;
    color specularcolor = 1;
    color tint = color "hsv" (0.5, 1, 1);
    point origin = point "shader" (0, 0, 0);
    vector up = vector "world" (0, 1, 0);
    normal nn = normal (0, 0, 1);
    matrix m = matrix "current" 1;
    string texname = "";
    float weights[3] = {1, 2, 3};
    output varying float mask = 0;)
{
    normal Nf = faceforward(normalize(N), I);
    vector V = -normalize(I);
    Oi = Os;
    Ci = Os * (Cs * (Ka * ambient() + Kd * diffuse(Nf)) + specularcolor * Ks * specular(Nf, V, roughness));
    if (texname != "")
        Ci *= color texture(texname[1], s, t, "blur", 0.01);
    mask = weights[1] * (1 - t);
}
