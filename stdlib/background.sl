/* background: an imager that composites the image over a constant
 * background colour, leaving every pixel opaque. */
imager
background(
    color background = 1;)
{
    Ci += (1 - alpha) * background;
    Oi = 1;
}
