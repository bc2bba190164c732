#include "missing.h"
surface pee() {}
