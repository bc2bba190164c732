/* an endless loop (its condition never becomes false) is stopped by --budget;
   the message names the loop's line */
surface t(output varying float r = 0)
{
    float i = 0;
    r = 1;
    if (u > 0.5) {
        while (u >= 0) {
            i += 1;
        }
    }
    r = 2;
}
