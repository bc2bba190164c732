surface arity()
{
    color c = color (1, 2);
    matrix m = matrix (1, 2, 3, 4);
    Ci = 1;
}
