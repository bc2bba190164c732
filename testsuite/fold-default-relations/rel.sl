surface rel(
    float lt = 1 < 2 ? 1 : 0;
    float le = 2 <= 2 ? 1 : 0;
    float gt = 1 > 2 ? 1 : 0;
    float ge = 1 >= 2 ? 1 : 0;
    float eq = 3 == 3 ? 1 : 0;
    float ne = 3 != 3 ? 1 : 0;
    float andop = 1 < 2 && 3 < 4 ? 1 : 0;
    float orop = 1 > 2 || 3 > 4 ? 1 : 0;
    float notop = !(1 > 2) ? 1 : 0;
    float prec = 1 < 2 || 1 < 0 && 0 > 1 ? 1 : 0;)
{
}
