surface fb(
    float a = sqrt(16) + pow(2, 10);
    float b = min(5, 2) + max(1, 7);
    float d = mod(-1, 4);
    float e = floor(-1.5) + ceil(1.25) + round(2.5);
    float f = abs(-3) + exp(0) + sin(0) + cos(0);
    float g = atan(1, 1) * 4;)
{
}
