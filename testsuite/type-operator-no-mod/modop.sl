surface modop()
{
    float a = 7, b = 3;
    float c = a % b;
    Ci = c;
}
