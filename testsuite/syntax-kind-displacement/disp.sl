displacement disp(float Km = 0.1)
{
    P += Km * noise(P) * normalize(N);
    N = calculatenormal(P);
}
