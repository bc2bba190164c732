#ifndef SIZE
#define SIZE 1
#endif
#ifdef DEBUG
#define MODE "debug"
#else
#define MODE "release"
#endif

surface defs(float size = SIZE; string mode = MODE; float flag = FLAG)
{
}
