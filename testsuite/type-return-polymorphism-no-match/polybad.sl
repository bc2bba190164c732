surface polybad()
{
    string sn = noise(P);
    Ci = 0;
}
