surface kw()
{
    float color = 1;
    Ci = 1;
}
