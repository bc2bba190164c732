/* BMRT's fulltrace() of a ray towards the sphere at (0.5, 0.5, 0.6), which
   hits it, and of the opposite ray, which misses. */
surface ft(output varying float hit = -1, dist = -1, miss = -1, missdist = -1;
           output varying color seen = -1, unseen = -1;
           output varying point ph = 0, pm = 0; output varying vector nh = 0, rm = 0)
{
    vector toward = point(0.5, 0.5, 0.6) - P;
    point pmiss = 0, phit = 0;
    vector rmiss = 0, nhit = 0;
    hit = fulltrace(P, toward, seen, dist, ph, nh, pmiss, rmiss);
    miss = fulltrace(P, -toward, unseen, missdist, phit, nhit, pm, rm);
}
