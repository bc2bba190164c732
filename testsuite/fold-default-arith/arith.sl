surface arith(
    float a = 1 + 2 * 3;
    float b = (1 + 2) * 3;
    float c = 10 - 4 - 3;
    float d = 12 / 4 / 3;
    float e = -(2 + 3);
    float f = - - 4;
    float g = 2 * -3;
    float h = 1.0 / 8;)
{
}
