surface mat(
    matrix ident = 1;
    matrix zero = 0;
    matrix twice = 2;
    matrix rows = matrix (1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);
    matrix world = matrix "world" 1;
    matrix shader16 = matrix "shader" (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);)
{
}
