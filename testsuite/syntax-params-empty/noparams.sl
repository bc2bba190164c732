surface noparams()
{
    Ci = Cs;
}
