// Sheen's version, for tools, object files and the preprocessor's
// predefined macros.
#pragma once

#define SHEEN_VERSION_MAJOR 0
#define SHEEN_VERSION_MINOR 1
#define SHEEN_VERSION_PATCH 0
// MAJOR*10000 + MINOR*100 + PATCH, as the preprocessor macro SHEEN_VERSION.
#define SHEEN_VERSION (SHEEN_VERSION_MAJOR * 10000 + SHEEN_VERSION_MINOR * 100 + SHEEN_VERSION_PATCH)
#define SHEEN_VERSION_STRING "0.1.0"
