surface cdot(float k = 1)
{
    Ci = k * (Cs . Os);
}
