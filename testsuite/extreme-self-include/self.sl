#include "self.h"
surface self() { Ci = 1; }
