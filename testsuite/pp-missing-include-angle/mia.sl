#include <nosuch/header.h>
surface mia() { }
