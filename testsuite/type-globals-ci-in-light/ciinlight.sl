light ciinlight()
{
    Ci = 1;
    illuminate(P)
        Cl = Cs;
}
