transformation xf()
{
}
