surface unk()
{
    Ci = frobnicate(1, 2);
    Oi = normalise(N);
    /* Plugin shadeops, not typos: a third of a short name changed is
       another word, so no "did you mean 'raylevel'/'diffuse'". */
    Ci += rayserver(P, 16, "key");  /* the ray server's areashadow form */
    Ci += diffuse_wrap(N, 0.5);
    /* Two edits is a typo still. */
    Ci += environmnet("sky.env", I);
}
