imager img(color bg = color (0, 0, 0.2))
{
    Ci += (1 - alpha) * bg;
    Oi = 1;
}
