#define OTHERJ 4
