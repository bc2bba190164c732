/* A macro given more arguments than it takes, as K-3D's crayon shader calls
   its header's one-argument snoise(p) with two: the last parameter takes the
   rest, commas included. */
#define signedmix(t) (2 * mix(t) - 1)
#define lerp(a, b) mix(a, b)

surface surplus(output varying float m = 0; output varying float h = 0)
{
    m = signedmix(0, 1, u);             /* 2 * mix(0, 1, u) - 1 */
    h = lerp(2, 4, max(v, 0.25));       /* mix(2, 4, max(v, 0.25)) */
}
