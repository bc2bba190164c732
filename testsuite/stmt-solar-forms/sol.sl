light sol(vector dir = vector (0, 0, 1); float angle = 0)
{
    solar()
        Cl = 0.1;
    solar(dir, angle) {
        Cl += length(L);
    }
}
