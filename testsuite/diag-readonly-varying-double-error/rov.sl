surface rov()
{
    E = P;
}
