/* derivatives on small grids (one point: 0; two points: first-order difference),
   neighbours of +-3e38 (inf at the edges, never NaN), and inside a varying
   if (inactive neighbours still count: they keep their last value) */
surface t(output varying float d1 = 0, d2 = 0, dh = 0, dm = 0)
{
    d1 = Du(u * u);
    d2 = Dv(u * v);
    float h = (u > 0.5) ? 3e38 : -3e38;
    dh = Du(h);
    float x = u * u;
    if (u > 0.3)
        dm = Du(x);             /* all points of x hold u*u: 2u */
}
