surface incop()
{
    float a = 7;
    a++;
    Ci = a;
}
