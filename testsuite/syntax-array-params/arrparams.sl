surface arrparams(
    float weights[3] = {0.25, 0.5, 0.75};
    color tints[2] = {color (1, 0, 0), 1};
    string maps[2] = {"a.tx", "b.tx"};
    point pts[2] = {point (1, 2, 3), 0};)
{
    Ci = tints[0] * weights[1] + tints[1] * weights[2];
}
