imager gimg()
{
    Ci = Ci * alpha + xcomp(P);
    Oi = 1;
    color c = Cs;
}
