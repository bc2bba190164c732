#ifndef LEVEL
#define LEVEL 2
#endif
#if LEVEL == 1
#define NAME "one"
#elif LEVEL == 2 && defined(LEVEL)
#define NAME "two"
#else
#define NAME "other"
#endif
#if defined(NOPE) || !defined LEVEL
#error "should not get here"
#endif
#if 0
this is not shading language at all ;;; {{{
#endif

surface ifs(string name = NAME)
{
}
