surface ustr(string name = "abc)
{
    Ci = 1;
}
