float outer(float x)
{
    float inner(float y)
    {
        return outer(y - 1);
    }
    return inner(x);
}

surface recur2()
{
    Ci = outer(3);
}
