surface relval()
{
    float a = (s < t);
    color c = s > 0.5 && t > 0.5;
    Ci = a;
}
