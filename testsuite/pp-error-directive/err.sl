#ifndef NEEDED
#error NEEDED must be defined
#endif
surface err() { }
