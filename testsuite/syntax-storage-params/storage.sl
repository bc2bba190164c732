surface storage(
    uniform float uf = 1;
    varying float vf = 2;
    float df = 3;
    output float of = 0;
    output varying color ovc = 0;
    output uniform string ous = "x";)
{
    ovc = Cs * vf;
    of = uf + df;
    Ci = ovc;
}
