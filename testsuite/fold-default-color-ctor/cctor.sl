surface cctor(
    color red = color (1, 0, 0);
    color gray = 0.5;
    color cast = color 0.25;
    color sum = color (1, 0, 0) + color (0, 0.5, 0);
    color scaled = 2 * color (0.1, 0.2, 0.3);
    color rgb = color "rgb" (0.1, 0.2, 0.3);)
{
}
