/* fresnel: Kr is the mean of the s and p reflectances, Kt = 1 - Kr; R and T are
   reflect and refract; both forms agree; TIR gives Kr = 1, Kt = 0 */
surface t(output varying float kr = 0, kt = 0, sum = 0, same = 0, kr2 = 0, kt2 = 0;
          output varying vector R = 0, T = 0)
{
    vector Nn = vector(0, 0, 1);
    vector In = normalize(vector(u * 3, v - 0.5, -1));
    float kra, kta;
    fresnel(In, Nn, 1 / 1.5, kr, kt, R, T);        /* entering glass */
    fresnel(In, Nn, 1 / 1.5, kra, kta);
    sum = kr + kt;
    same = (kra == kr && kta == kt) ? 1 : 0;
    fresnel(In, Nn, 1.5, kr2, kt2);                /* leaving glass: TIR beyond the critical angle */
}
