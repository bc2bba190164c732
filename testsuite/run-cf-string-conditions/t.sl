/* varying strings in conditions: == and != split the points; a uniform string
   parameter in a uniform condition */
surface t(string mode = "b"; output varying float r = 0; output varying float q = 0)
{
    string s = "a";
    if (u > 0.3) s = "b";
    if (u > 0.7) s = "c";
    if (s == mode)
        r = 1;
    else if (s != "a")
        r = 2;
    else
        r = 3;
    if (mode == "b")
        q = (s == "c") ? 10 : 20;
    else
        q = -1;
}
