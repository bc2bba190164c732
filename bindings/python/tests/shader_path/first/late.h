#define LATE 3
