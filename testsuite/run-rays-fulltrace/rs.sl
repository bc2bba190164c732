/* The ray server's forms, as Advanced RenderMan's rayserver.h writes
   trace(), visibility(), rayhittest() and fulltrace() for PRMan: points and
   directions in "world" space. */
#define worldp(p) transform("world", p)
#define worldv(v) vtransform("world", v)
surface rs(output varying color seen = -1; output varying float vis = -1, dist = -1, hit = -1, fulldist = -1;
           output varying point ph = 0; output varying normal nh = 0)
{
    vector toward = point(0.5, 0.5, 0.6) - P;
    seen = rayserver(worldp(P), worldv(toward));
    vis = rayserver(worldp(P), worldp(P + 2 * toward));
    dist = rayserver(worldp(P), worldv(toward), ph, nh);
    color c;
    point p1 = 0, p2 = 0;
    vector n1 = 0, r1 = 0;
    hit = rayserver(worldp(P), worldv(toward), c, fulldist, p1, n1, p2, r1);
}
