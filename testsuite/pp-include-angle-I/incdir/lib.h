#define LIBK 3
