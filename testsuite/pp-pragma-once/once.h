#pragma once
#define ONCE 2
float f(float x) { return x; }
