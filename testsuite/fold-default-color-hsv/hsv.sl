surface hsv(color red = color "hsv" (0, 1, 1); color gray = color "hsl" (0, 0, 0.5))
{
}
