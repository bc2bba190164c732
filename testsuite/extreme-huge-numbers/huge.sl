surface huge(float big = 1e38; float tiny = 1e-38; float prec = 0.1 + 0.2; float neg0 = -0.0)
{
}
