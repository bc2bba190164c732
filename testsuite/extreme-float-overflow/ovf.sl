surface ovf(float big = 1e39; float bigger = 1e38 * 10)
{
}
