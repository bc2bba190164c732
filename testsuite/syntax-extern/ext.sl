surface ext(float Kd = 0.8; color tint = 1)
{
    color Ct = Cs;
    color shade(normal Nn)
    {
        extern float Kd;
        extern color tint;
        extern color Ct;
        return Kd * tint * Ct * diffuse(Nn);
    }
    Ci = shade(normalize(N));
}
