light illu(point from = point "shader" (0, 0, 0); vector axis = vector "shader" (0, 0, 1); float angle = radians(30))
{
    illuminate(from)
        Cl = 1 / (L . L);
    illuminate(from, axis, angle) {
        Cl += color (1, 0, 0);
        Ol = 1;
    }
}
