#define KK 9
