surface cpm()
{
    color c = Cs + P;
    color d = Cs * N;
    float e = Cs == P ? 1 : 0;
    Ci = c + d + e;
}
