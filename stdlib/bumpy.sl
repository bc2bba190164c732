/* bumpy: moves the surface along its normal by Km times the value of the
 * texture map texturename, then recomputes the normal. */
displacement
bumpy(
    float Km = 1;
    string texturename = "";)
{
    if (texturename != "") {
        float amp = Km * float texture(texturename, s, t);
        P += amp * normalize(N);
        N = calculatenormal(P);
    }
}
