surface badcast(string name = "x")
{
    float f = float name;
    Ci = f;
}
