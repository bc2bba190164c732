#include "native_kernels.h"

#include "kernel_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sheen::bench {

Scratch::Scratch(int n, int count) : n_(n), data_(size_t(n) * size_t(count), 0.f) {}

const char* native_isa() {
#if defined(__AVX512F__)
    return "AVX-512";
#elif defined(__AVX2__)
    return "AVX2+FMA (no FMA contraction)";
#else
    return "SSE2";
#endif
}

namespace {

// ---- the interpreter's scalar semantics ---------------------------------------------

inline float sdiv(float x, float y) { return y != 0.f ? x / y : 0.f; }  // Div kernel
inline float fmax0(float x) { return x > 0.f ? x : 0.f; }                  // max(x, 0) for x not NaN
inline float ssqrt(float x) { return x <= 0.f ? 0.f : std::sqrt(x); }
inline float dot3(float ax, float ay, float az, float bx, float by, float bz) { return ax * bx + ay * by + az * bz; }
// normalize: through double, as kernels_geometry.h does.
inline void normalize3(float x, float y, float z, float& ox, float& oy, float& oz) {
    double len = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
    if (len == 0) {
        ox = oy = oz = 0.f;
        return;
    }
    ox = float(x / len);
    oy = float(y / len);
    oz = float(z / len);
}

// ---- per-operation loops ------------------------------------------------------------------

#define LOOP for (int i = 0; i < n; ++i)
void mul(float* r, const float* a, const float* b, int n) { LOOP r[i] = a[i] * b[i]; }
void muls(float* r, const float* a, float b, int n) { LOOP r[i] = a[i] * b; }
void add(float* r, const float* a, const float* b, int n) { LOOP r[i] = a[i] + b[i]; }
void adds(float* r, const float* a, float b, int n) { LOOP r[i] = a[i] + b; }
void sub(float* r, const float* a, const float* b, int n) { LOOP r[i] = a[i] - b[i]; }
void rsubs(float* r, float a, const float* b, int n) { LOOP r[i] = a - b[i]; }
void divs(float* r, const float* a, float b, int n) { LOOP r[i] = sdiv(a[i], b); }
void neg(float* r, const float* a, int n) { LOOP r[i] = -a[i]; }
void fill(float* r, float a, int n) { LOOP r[i] = a; }
void copy(float* r, const float* a, int n) { LOOP r[i] = a[i]; }
void max0(float* r, const float* a, int n) { LOOP r[i] = fmax0(a[i]); }
void sqrt_(float* r, const float* a, int n) { LOOP r[i] = ssqrt(a[i]); }
void pows(float* r, const float* a, float b, int n) { LOOP r[i] = std::pow(a[i], b); }
void dot(float* r, float* const a[3], float* const b[3], int n) {
    LOOP r[i] = dot3(a[0][i], a[1][i], a[2][i], b[0][i], b[1][i], b[2][i]);
}
void dotu(float* r, float* const a[3], const float b[3], int n) {
    LOOP r[i] = dot3(a[0][i], a[1][i], a[2][i], b[0], b[1], b[2]);
}
void normalize(float* const r[3], const float* const a[3], int n) {
    LOOP normalize3(a[0][i], a[1][i], a[2][i], r[0][i], r[1][i], r[2][i]);
}
void faceforward(float* const r[3], float* const nn[3], const float* const I[3], const float* const Ng[3], int n) {
    LOOP {
        float s = dot3(I[0][i], I[1][i], I[2][i], Ng[0][i], Ng[1][i], Ng[2][i]) > 0.f ? -1.f : 1.f;
        for (int c = 0; c < 3; ++c) r[c][i] = s < 0.f ? -nn[c][i] : nn[c][i];
    }
}
void mix(float* r, float x, float y, const float* a, int n) { LOOP r[i] = x * (1.f - a[i]) + y * a[i]; }
void select(float* r, const float* cond, const float* a, int n) { LOOP r[i] = cond[i] != 0.f ? a[i] : r[i]; }
void ge0(float* r, const float* a, int n) { LOOP r[i] = a[i] >= 0.f ? 1.f : 0.f; }
#undef LOOP

// ---- Sheen's noise kernel -------------------------------------------------------------

// float noise(point) over n points: pp holds three planes of n floats.
void noise(float* out, float* pp, int n) {
    static const Kernel kernel =
        KernelTable::standard().find("noise", {TypeDesc(BaseType::Float), TypeDesc(BaseType::Point)});
    if (!kernel) throw std::runtime_error("no noise kernel");
    Arg args[2];
    args[0].type = TypeDesc(BaseType::Float);
    args[0].varying = true;
    args[0].comps = 1;
    args[0].npoints = n;
    args[0].f = out;
    args[1].type = TypeDesc(BaseType::Point);
    args[1].varying = true;
    args[1].comps = 3;
    args[1].npoints = n;
    args[1].f = pp;
    KernelContext ctx;
    ctx.args = args;
    ctx.nargs = 2;
    ctx.mask.npoints = n;
    kernel(ctx);
}

// bench_arith's constants, round by round: x = x * y + A; y = y * B - x / C.
constexpr float kA[10] = {0.5f, 0.31f, 0.27f, 0.43f, 0.38f, 0.22f, 0.47f, 0.35f, 0.29f, 0.41f};
constexpr float kB[10] = {0.75f, 0.81f, 0.77f, 0.69f, 0.83f, 0.79f, 0.71f, 0.87f, 0.73f, 0.85f};
constexpr float kC[10] = {8.0f, 7.0f, 9.0f, 6.5f, 7.5f, 8.5f, 6.0f, 9.5f, 5.5f, 10.0f};

// bench_plastic's parameters (the defaults).
constexpr float kKa = 0.1f, kKd = 0.6f, kKs = 0.4f, kRoughness = 0.1f, kFreq = 4.f;
constexpr float kBase0[3] = {0.8f, 0.3f, 0.1f}, kBase1[3] = {0.2f, 0.5f, 0.9f};

// velvet_fixed_light's parameters (the defaults).
constexpr float vKa = 0.05f, vKd = 0.1f, vBackscatter = 0.1f, vEdginess = 10.f, vSheen = 0.25f,
                vRoughness = 0.1f, vLightcolor = 1.f, vAmbient = 0.2f;
constexpr float vLightdir[3] = {1.f, 1.f, -1.f};

}  // namespace

// ---- bench_arith -----------------------------------------------------------------------

int arith_scratch_planes() { return 2 + 50 + 1; }

void arith_fused(const NativeIO& io) {
    const int n = io.n;
    // Non-aliasing planes, or GCC keeps the loop scalar (too many alias checks).
    const float* __restrict u = io.u;
    const float* __restrict v = io.v;
    float *__restrict c0 = io.Ci[0], *__restrict c1 = io.Ci[1], *__restrict c2 = io.Ci[2];
    float *__restrict o0 = io.Oi[0], *__restrict o1 = io.Oi[1], *__restrict o2 = io.Oi[2];
    for (int i = 0; i < n; ++i) {
        float x = u[i], y = v[i];
        // The rounds written out, so that every divisor is a literal (the
        // interpreter's safe division by a non-zero constant is a division).
#define ROUND(A, B, C) x = x * y + A; y = y * B - x / C;
        ROUND(0.5f, 0.75f, 8.0f) ROUND(0.31f, 0.81f, 7.0f) ROUND(0.27f, 0.77f, 9.0f) ROUND(0.43f, 0.69f, 6.5f)
        ROUND(0.38f, 0.83f, 7.5f) ROUND(0.22f, 0.79f, 8.5f) ROUND(0.47f, 0.71f, 6.0f) ROUND(0.35f, 0.87f, 9.5f)
        ROUND(0.29f, 0.73f, 5.5f) ROUND(0.41f, 0.85f, 10.0f)
#undef ROUND
        o0[i] = o1[i] = o2[i] = 1.f;
        c0[i] = x;
        c1[i] = y;
        c2[i] = x * y;
    }
}

void arith_perop(const NativeIO& io, Scratch& s) {
    const int n = io.n;
    // Every operation's result in its own array, as the compiled code has it.
    const float* x = io.u;
    const float* y = io.v;
    int t = 0;
    for (int r = 0; r < 10; ++r) {
        float* xy = s[t++];
        mul(xy, x, y, n);
        float* nx = s[t++];
        adds(nx, xy, kA[r], n);
        float* yb = s[t++];
        muls(yb, y, kB[r], n);
        float* xc = s[t++];
        divs(xc, nx, kC[r], n);
        float* ny = s[t++];
        sub(ny, yb, xc, n);
        x = nx;
        y = ny;
    }
    for (int c = 0; c < 3; ++c) fill(io.Oi[c], 1.f, n);
    copy(io.Ci[0], x, n);
    copy(io.Ci[1], y, n);
    mul(io.Ci[2], x, y, n);
}

// ---- bench_plastic ----------------------------------------------------------------------

namespace {

// Everything after the fBm, for one point: f is the fBm sum.
inline void plastic_shade(const NativeIO& io, int i, float f, const float L[3], float spec_scale[3]) {
    float t = sdiv(f, 1.875f);
    float base[3];
    for (int c = 0; c < 3; ++c) base[c] = kBase0[c] * (1.f - t) + kBase1[c] * t;
    float nx, ny, nz;
    normalize3(io.N[0][i], io.N[1][i], io.N[2][i], nx, ny, nz);
    if (dot3(io.I[0][i], io.I[1][i], io.I[2][i], io.Ng[0][i], io.Ng[1][i], io.Ng[2][i]) > 0.f) {
        nx = -nx;
        ny = -ny;
        nz = -nz;
    }
    float vx, vy, vz;
    normalize3(io.I[0][i], io.I[1][i], io.I[2][i], vx, vy, vz);
    vx = -vx;
    vy = -vy;
    vz = -vz;
    float hx, hy, hz;
    normalize3(L[0] + vx, L[1] + vy, L[2] + vz, hx, hy, hz);
    float ndl = fmax0(dot3(nx, ny, nz, L[0], L[1], L[2]));
    float ndh = fmax0(dot3(nx, ny, nz, hx, hy, hz));
    float spec = std::pow(ndh, sdiv(1.f, kRoughness));
    float diffuse = kKa + kKd * ndl;
    for (int c = 0; c < 3; ++c) {
        io.Oi[c][i] = io.Os[c][i];
        io.Ci[c][i] = io.Os[c][i] * (base[c] * diffuse + spec_scale[c] * spec);
    }
}

void light_dir(float L[3]) { normalize3(1.f, 1.f, -1.f, L[0], L[1], L[2]); }

}  // namespace

int plastic_scratch_planes() { return 40; }

void plastic_fused(const NativeIO& io) {
    constexpr int B = 64;  // the noise kernel's block
    float L[3], spec_scale[3];
    light_dir(L);
    for (int c = 0; c < 3; ++c) spec_scale[c] = 1.f * kKs;
    float pp[3 * B], nz[B];
    for (int i0 = 0; i0 < io.n; i0 += B) {
        int m = std::min(B, io.n - i0);
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < m; ++k) pp[c * m + k] = io.P[c][i0 + k] * kFreq;
        float f[B] = {};
        float amp = 1.f;
        for (int oct = 0; oct < 4; ++oct) {
            noise(nz, pp, m);
            for (int k = 0; k < m; ++k) f[k] = f[k] + amp * nz[k];
            for (int k = 0; k < 3 * m; ++k) pp[k] = pp[k] * 2.f;
            amp = amp * 0.5f;
        }
        for (int k = 0; k < m; ++k) plastic_shade(io, i0 + k, f[k], L, spec_scale);
    }
}

void plastic_perop(const NativeIO& io, Scratch& s) {
    const int n = io.n;
    float L[3], spec_scale[3];
    light_dir(L);
    for (int c = 0; c < 3; ++c) spec_scale[c] = 1.f * kKs;
    // pp: three contiguous planes (s[0..2]); noise out s[3]; f alternates.
    float* pp = s[0];
    for (int c = 0; c < 3; ++c) muls(pp + size_t(c) * size_t(n), io.P[c], kFreq, n);
    float* f = s[4];
    fill(f, 0.f, n);
    float amp = 1.f;
    for (int oct = 0; oct < 4; ++oct) {
        float* nz = s[3];
        noise(nz, pp, n);
        float* an = s[5 + 2 * oct];
        muls(an, nz, amp, n);
        float* nf = s[6 + 2 * oct];
        add(nf, f, an, n);
        f = nf;
        for (int c = 0; c < 3; ++c) muls(pp + size_t(c) * size_t(n), pp + size_t(c) * size_t(n), 2.f, n);
        amp = amp * 0.5f;
    }
    float* t = s[13];
    divs(t, f, 1.875f, n);
    float* base[3] = {s[14], s[15], s[16]};
    for (int c = 0; c < 3; ++c) mix(base[c], kBase0[c], kBase1[c], t, n);
    float* nn[3] = {s[17], s[18], s[19]};
    normalize(nn, io.N, n);
    float* Nf[3] = {s[20], s[21], s[22]};
    faceforward(Nf, nn, io.I, io.Ng, n);
    float* ni[3] = {s[23], s[24], s[25]};
    normalize(ni, io.I, n);
    float* V[3] = {s[26], s[27], s[28]};
    for (int c = 0; c < 3; ++c) neg(V[c], ni[c], n);
    float* LV[3] = {s[29], s[30], s[31]};
    for (int c = 0; c < 3; ++c) adds(LV[c], V[c], L[c], n);
    float* H[3] = {s[32], s[33], s[34]};
    normalize(H, LV, n);
    float* d = s[35];
    dotu(d, Nf, L, n);
    float* ndl = s[36];
    max0(ndl, d, n);
    dot(d, Nf, H, n);
    float* ndh = s[37];
    max0(ndh, d, n);
    float* spec = s[38];
    pows(spec, ndh, sdiv(1.f, kRoughness), n);
    float* diff = s[39];
    muls(d, ndl, kKd, n);
    adds(diff, d, kKa, n);
    for (int c = 0; c < 3; ++c) {
        copy(io.Oi[c], io.Os[c], n);
        mul(LV[c], base[c], diff, n);     // base * diffuse
        muls(H[c], spec, spec_scale[c], n);  // specularcolor * Ks * spec
        add(V[c], LV[c], H[c], n);
        mul(io.Ci[c], io.Os[c], V[c], n);
    }
}

// ---- velvet_fixed_light --------------------------------------------------------------------

int velvet_scratch_planes() { return 32; }

void velvet_fused(const NativeIO& io) {
    float Ln[3];
    normalize3(vLightdir[0], vLightdir[1], vLightdir[2], Ln[0], Ln[1], Ln[2]);
    const float clsheen = vLightcolor * vSheen;
    const float inv_rough = sdiv(1.f, vRoughness);
    for (int i = 0; i < io.n; ++i) {
        float nx, ny, nz;
        normalize3(io.N[0][i], io.N[1][i], io.N[2][i], nx, ny, nz);
        if (dot3(io.I[0][i], io.I[1][i], io.I[2][i], io.Ng[0][i], io.Ng[1][i], io.Ng[2][i]) > 0.f) {
            nx = -nx;
            ny = -ny;
            nz = -nz;
        }
        float vx, vy, vz;
        normalize3(io.I[0][i], io.I[1][i], io.I[2][i], vx, vy, vz);
        vx = -vx;
        vy = -vy;
        vz = -vz;
        float shiny = 0.f, diffuse = 0.f;
        float ln_nf = dot3(Ln[0], Ln[1], Ln[2], nx, ny, nz);
        if (ln_nf >= 0.f) {
            float cosine = fmax0(dot3(Ln[0], Ln[1], Ln[2], vx, vy, vz));
            shiny = shiny + clsheen * std::pow(cosine, inv_rough) * vBackscatter;
            cosine = fmax0(dot3(nx, ny, nz, vx, vy, vz));
            float sine = ssqrt(1.f - cosine * cosine);
            shiny = shiny + clsheen * std::pow(sine, vEdginess) * ln_nf;
            diffuse = diffuse + vLightcolor * ln_nf;
        }
        float amb = vKa * vAmbient;
        for (int c = 0; c < 3; ++c) {
            io.Oi[c][i] = io.Os[c][i];
            io.Ci[c][i] = io.Os[c][i] * (amb + vKd * diffuse) * io.Cs[c][i] + shiny;
        }
    }
}

void velvet_perop(const NativeIO& io, Scratch& s) {
    const int n = io.n;
    float Ln[3];
    normalize3(vLightdir[0], vLightdir[1], vLightdir[2], Ln[0], Ln[1], Ln[2]);
    const float clsheen = vLightcolor * vSheen;
    float* nn[3] = {s[0], s[1], s[2]};
    normalize(nn, io.N, n);
    float* Nf[3] = {s[3], s[4], s[5]};
    faceforward(Nf, nn, io.I, io.Ng, n);
    float* ni[3] = {s[6], s[7], s[8]};
    normalize(ni, io.I, n);
    float* V[3] = {s[9], s[10], s[11]};
    for (int c = 0; c < 3; ++c) neg(V[c], ni[c], n);
    // The light's colour is grey and uniform: one plane stands for three.
    float* shiny = s[12];
    fill(shiny, 0.f, n);
    float* diffuse = s[13];
    fill(diffuse, 0.f, n);
    float* ln_nf = s[14];
    dotu(ln_nf, Nf, Ln, n);
    float* cone = s[15];
    ge0(cone, ln_nf, n);
    // Inside the cone, computed for every lane and blended, as the interpreter does.
    float* d = s[16];
    dotu(d, V, Ln, n);
    float* cosine = s[17];
    max0(cosine, d, n);
    float* p = s[18];
    pows(p, cosine, sdiv(1.f, vRoughness), n);
    float* a = s[19];
    muls(a, p, clsheen, n);
    float* b = s[20];
    muls(b, a, vBackscatter, n);
    float* sh1 = s[21];
    add(sh1, shiny, b, n);
    dot(d, Nf, V, n);
    float* cos2 = s[22];
    max0(cos2, d, n);
    float* sq = s[23];
    mul(sq, cos2, cos2, n);
    float* om = s[24];
    rsubs(om, 1.f, sq, n);
    float* sine = s[25];
    sqrt_(sine, om, n);
    float* ps = s[26];
    pows(ps, sine, vEdginess, n);
    float* e = s[27];
    muls(e, ps, clsheen, n);
    float* g = s[28];
    mul(g, e, ln_nf, n);
    float* sh2 = s[29];
    add(sh2, sh1, g, n);
    select(shiny, cone, sh2, n);
    float* dl = s[30];
    muls(dl, ln_nf, vLightcolor, n);
    float* df = s[31];
    add(df, diffuse, dl, n);
    select(diffuse, cone, df, n);
    float amb = vKa * vAmbient;
    muls(d, diffuse, vKd, n);
    adds(a, d, amb, n);
    for (int c = 0; c < 3; ++c) {
        copy(io.Oi[c], io.Os[c], n);
        mul(b, io.Os[c], a, n);
        mul(e, b, io.Cs[c], n);
        add(io.Ci[c], e, shiny, n);
    }
}

}  // namespace sheen::bench
