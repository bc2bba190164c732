/* filterstep: step(edge, x) averaged over the footprint with each filter's
   weights; one-value form (width from the derivatives) and two-value form */
surface t(output varying float bx = 0, tr = 0, cr = 0, ga = 0, two = 0, wid = 0)
{
    bx = filterstep(0.53, u, "filter", "box");
    tr = filterstep(0.53, u, "filter", "triangle");
    cr = filterstep(0.53, u);                             /* catmull-rom, the default */
    ga = filterstep(0.53, u, "filter", "gaussian");
    two = filterstep(0.3, u, u + 0.5, "filter", "box");
    wid = filterstep(0.53, u, "filter", "triangle", "width", 3);
}
