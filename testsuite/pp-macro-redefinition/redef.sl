#define K 1
#define K 2
#undef K
#define K 3
surface redef(float k = K) { }
