surface relar()
{
    float b = 1 + (s == t);
    Ci = b * (u < v);
}
