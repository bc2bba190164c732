surface unk()
{
    Ci = frobnicate(1, 2);
    Oi = normalise(N);
    /* Renderer extensions, not typos: a third of a short name changed is
       another word, so no "did you mean 'incident'/'raylevel'/'bake'". */
    Ci += indirect(P, N);
    Ci += rayserver(P, I);
    Ci += bake3d_brdf("pts", "", P, N);
    /* Two edits is a typo still. */
    Ci += environmnet("sky.env", I);
}
