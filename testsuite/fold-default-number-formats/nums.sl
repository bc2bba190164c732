surface nums(float a = 1.; float b = .5; float c = 1e3; float d = 1.5E-2; float e = 2.5e+1; float f = 007; float g = 0.1)
{
}
