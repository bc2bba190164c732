/* The course notes' velvet (../shared/seed-shaders/velvet.sl) with its
   illuminance loop replaced by one light of fixed direction and colour:
   the same math per point, no light shaders. illuminance (P, Nf, PI/2)
   becomes the cone test Ln . Nf >= 0; ambient() is a constant ambient
   light; diffuse(Nf) is the one light's Cl * (Ln . Nf) inside the cone. */
surface
velvet_fixed_light(float Ka = 0.05, Kd = 0.1, Ks = 0.1; float backscatter = 0.1,
      edginess = 10; color sheen = .25; float roughness = .1;
      vector lightdir = vector(1, 1, -1); color lightcolor = 1;
      color ambientcolor = 0.2) {
    float sqr(float f) { return f*f; }

    normal Nf = faceforward (normalize(N), I);
    vector V = -normalize (I);

    color shiny = 0;
    color diffuse_sum = 0;
    vector Ln = normalize ( lightdir );
    color Cl = lightcolor;
    if (Ln . Nf >= 0) {
        float cosine = max ( Ln.V, 0 );
        shiny += Cl * sheen * pow (cosine, 1.0/roughness) * backscatter;

        cosine = max ( Nf.V, 0 );
        float sine = sqrt (1.0-sqr(cosine));
        shiny += Cl * sheen * pow (sine, edginess) * (Ln . Nf);
        diffuse_sum += Cl * (Ln . Nf);
    }

    Oi = Os;
    Ci = Os * (Ka*ambientcolor + Kd*diffuse_sum) * Cs + shiny;
}
