#include "missing.h"
#include <also-missing.h>
#define REC(x) REC(x) + 1
#define ARGS(a, b) a b
#if
#elif 1 +
#endif
#line 7 "elsewhere.sl"
#error stop here
surface pp() { Ci = REC(1) + ARGS(1); }
/* unterminated comment
