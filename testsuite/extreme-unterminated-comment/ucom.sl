surface ucom()
{
    Ci = 1;
    /* this comment never ends
    Oi = 1;
}
