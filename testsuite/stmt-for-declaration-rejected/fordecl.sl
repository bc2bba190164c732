surface fordecl()
{
    for (float i = 0; i < 3; i += 1)
        Ci += i;
}
