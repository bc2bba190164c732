surface badch()
{
    Ci = 1 @ 2;
    Oi = `x`;
}
