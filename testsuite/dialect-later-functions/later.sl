/* Functions of later RenderMan versions, of BMRT and of RI 3.0 that this
   host has no data for: they compile, warn once per call site when they
   run, and give what a renderer without the feature gives (0). */
surface later(string causticmap = "caustics.pmap"; output varying float sum = 0)
{
    normal Nf = faceforward(normalize(N), I);
    color irr = photonmap(causticmap, P, Nf, "estimator", 50, "lookuptype", "irradiance");
    color c = caustic(P, Nf);
    float sh = areashadow("area.shd", P, "samples", 16, "blur", 0.01);
    point b = bump("bumps.tx", Nf, dPdu, dPdv);
    point b2 = bump("bumps.tx", Nf, dPdu, dPdv, s, t, "blur", 0.1);
    point b3 = bump("bumps.tx"[1], Nf, dPdu, dPdv, s, t, s + 0.1, t, s, t + 0.1, s + 0.1, t + 0.1, "swidth", 1);
    color sss = subsurface(P, Nf, "filename", "irradiance.ptc", "model", "grosjean", "scale", 0.1, "ior", 1.3,
                           "irradiance", irr);
    float __faceindex = 3;
    float pt = ptexture("map.ptx", 0, __faceindex, "blur", 0.01);
    color ptc = color ptexture("map.ptx", 0, __faceindex);
    /* A research fork of Aqsis's point-based functions, in each of its
       tables' forms; its shaders name a variable after the function. */
    color indirect = indirect(P, Nf, I, 0, "diffuse_ptc", "d.ptc", "maxsolidangle", 0.05);
    indirect += indirect("d.ptc", "nd.ptc", P, Nf, I, "microbufres", 10);
    color baked = bake3d_brdf("nd.ptc", "", P, Nf, "phong", 20) + bake3d_brdf("a", P, Nf, I, "diffuse_ptc", "d.ptc");
    baked += bake3d_diffuse("d.ptc", P, Nf, Cs, area(P)) + bake3d_nondiffuse("nd.ptc", P, Nf, Cs, area(P), "phong", 8);
    sum = comp(irr, 0) + comp(c, 1) + sh + xcomp(b) + ycomp(b2) + zcomp(b3) + comp(sss, 2) + pt + comp(ptc, 1) + comp(indirect, 0) +
          comp(baked, 2);
    Ci = irr + c;
}
