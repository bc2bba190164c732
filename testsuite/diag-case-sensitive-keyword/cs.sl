Surface cs()
{
    Ci = 1;
}
