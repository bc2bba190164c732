/* normalize of a zero vector is the zero vector; huge and tiny components
   neither overflow nor underflow (lengths in double) */
surface t(output varying vector nz = 0, nh = 0, nt = 0; output varying float lh = 0, lt = 0, lz = 0)
{
    vector z = vector(u - 0.5, 0, 0) * (v - 0.5);       /* zero where u or v is 0.5 */
    nz = normalize(z);
    nh = normalize(vector(3e30, -4e30, 0) * (u + 1));
    nt = normalize(vector(3e-30, 0, 4e-30) * (v + 1));
    lh = length(vector(3e30, 4e30, 0) * (u + 1));
    lt = length(vector(0, 3e-30, 4e-30));
    lz = length(z);
}
