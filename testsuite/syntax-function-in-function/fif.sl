float outer(float x)
{
    float helper(float y)
    {
        float deepest(float z) { return z + 1; }
        return deepest(y) * 2;
    }
    return helper(x) + helper(1);
}

surface fif()
{
    Ci = outer(s);
}
