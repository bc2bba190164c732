surface scope()
{
    {
        float inner(float g) { return g * 2; }
    }
    Ci = inner(1);
}
