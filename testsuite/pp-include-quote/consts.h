#define KVALUE 0.25
float sqr(float x) { return x * x; }
