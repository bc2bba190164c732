surface colcond()
{
    if (Cs)
        Ci = 1;
    while (P) Ci = 2;
    Oi = Cs ? Os : 0;
}
