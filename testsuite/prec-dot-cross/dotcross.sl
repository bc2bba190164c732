surface dotcross(
    float dot = vector (1, 2, 3) . vector (4, 5, 6);
    vector cross = vector (1, 0, 0) ^ vector (0, 1, 0);
    vector mulcross = vector (1, 0, 0) * vector (1, 1, 0) ^ vector (0, 1, 0) * vector (0, 1, 1);
    vector plusdot = vector (1, 1, 1) + vector (1, 0, 0) ^ vector (0, 1, 0);
    vector muldot = vector (1, 2, 3) * vector (1, 0, 0) . vector (2, 0, 0);
    float negdot = -vector (1, 2, 3) . vector (1, 1, 1);)
{
}
