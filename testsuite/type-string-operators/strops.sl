surface strops(string a = "x", b = "y")
{
    string c = a + b;
    float d = a < b ? 1 : 0;
    float e = a * 2;
    Ci = 0;
}
