surface line()
{
#line 100 "original.sl"
    Ci = nosuch;
#line 7
    Oi = alsonosuch;
}
