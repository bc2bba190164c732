#ifdef SHEEN
#define WHO "sheen"
#else
#define WHO "other"
#endif
surface pre(string who = WHO; float line = __LINE__; string file = __FILE__)
{
}
