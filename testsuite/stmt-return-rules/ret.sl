float noreturn(float x)
{
    float y = x;
}

void voidreturn(float x)
{
    return x;
}

surface ret()
{
    return 1;
}
