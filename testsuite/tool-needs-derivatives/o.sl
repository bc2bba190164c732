/* The globals whose derivatives the code needs come from the registry's
 * kNeedsDerivatives flag, the one that derivative tiles read: Du, and the
 * filtered lookups, here Aqsis's occlusion from a shadow map, which filters
 * like shadow() and once was missing from a list of its own in needs.cpp. */
surface o()
{
    float d = Du(s);
    Ci = occlusion("map.sm", P, N, 16) + d;
}
