surface nosug()
{
    Ci = zzqqxx;
}
