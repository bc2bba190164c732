surface nested(float Kd = 1)
{
    float sqr(float f) { return f * f; }
    normal Nf = faceforward(normalize(N), I);
    float k = sqr(Kd);
    {
        float cube(float g) { return g * sqr(g); }
        k += cube(2);
    }
    Ci = k * diffuse(Nf);
}
