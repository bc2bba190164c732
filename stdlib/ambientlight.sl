/* ambientlight: non-directional light of the same colour everywhere; it
 * reaches surfaces only through ambient(). */
light
ambientlight(
    float intensity = 1;
    color lightcolor = 1;)
{
    Cl = intensity * lightcolor;
}
