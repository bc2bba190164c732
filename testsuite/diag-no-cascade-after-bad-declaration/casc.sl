surface casc()
{
    float a = (1 + ;
    color c = color (1, 2);
    float b = a + 1;
    Ci = c * b;
}
