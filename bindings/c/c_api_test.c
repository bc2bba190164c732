/* The C API from C99: versions, compile errors with their diagnostics,
 * parameters, instances, grids, lights and outputs, the host's callbacks
 * (data, rays, textures, spaces) and the plugin search path, checked
 * against values computed here from the shaders' definitions.
 * Prints "N passed, M failed".
 *     c_api_test STDLIB_DIR PLUGIN_DIR */
#include <sheen/sheen.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int passed = 0, failed = 0;
#define CHECK(cond)                                                   \
    do {                                                              \
        if (cond) {                                                   \
            ++passed;                                                 \
        } else {                                                      \
            ++failed;                                                 \
            fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                             \
    } while (0)

static int printed = 0;
static void count_print(void* user, const char* text) {
    (void)user;
    (void)text;
    ++printed;
}
static int errors = 0;
static void count_error(void* user, const char* file, int line, const char* message) {
    (void)user;
    (void)message;
    if (strcmp(file, "err.sl") == 0 && line == 2) ++errors;
}

/* A float output of n points (at most 8) against the values wanted, within tol. */
static void check_float_output(sheen_context* ctx, sheen_execution* exec, const char* name, const float* want, int n,
                               double tol) {
    float got[8];
    int comps = 0;
    CHECK(n <= 8 && sheen_execution_output(ctx, exec, name, got, (size_t)n, &comps) == SHEEN_OK && comps == 1);
    for (int i = 0; i < n && i < 8; ++i) {
        if (fabs(got[i] - want[i]) > tol) fprintf(stderr, "%s[%d]: got %g, want %g\n", name, i, got[i], want[i]);
        CHECK(fabs(got[i] - want[i]) <= tol);
    }
}

/* One-point float outputs against the values wanted, each within its tol. */
static void check_one_point_outputs(sheen_context* ctx, sheen_execution* exec, const char* const* names,
                                    const float* want, const double* tol, int count) {
    for (int k = 0; k < count; ++k) check_float_output(ctx, exec, names[k], &want[k], 1, tol[k]);
}

/* What most tests shade: a shader compiled from source text on a context of
 * its own (with `host`, which may be NULL), one instance of it, an
 * execution and a batch of n points, precise math unless fixture_open_math
 * says otherwise. fixture_open is 0 when the shader does
 * not compile (the context is there, with the diagnostics); fixture_close
 * destroys whatever was made. */
typedef struct fixture {
    sheen_context* ctx;
    sheen_shader* shader;
    sheen_instance* inst;
    sheen_execution* exec;
    sheen_grid* grid;
} fixture;
static int fixture_open_math(fixture* f, const sheen_host* host, sheen_math math, const char* name,
                             const char* source, int n) {
    memset(f, 0, sizeof *f);
    CHECK(sheen_context_create(host, &f->ctx) == SHEEN_OK);
    CHECK(sheen_context_set_math(f->ctx, math) == SHEEN_OK);
    if (sheen_compile(f->ctx, name, source, NULL, &f->shader) != SHEEN_OK) return 0;
    CHECK(sheen_instance_create(f->ctx, f->shader, &f->inst) == SHEEN_OK);
    CHECK(sheen_execution_create(f->ctx, f->inst, &f->exec) == SHEEN_OK);
    CHECK(sheen_batch_create(f->ctx, n, &f->grid) == SHEEN_OK);
    return 1;
}
static int fixture_open(fixture* f, const sheen_host* host, const char* name, const char* source, int n) {
    return fixture_open_math(f, host, SHEEN_MATH_PRECISE, name, source, n);
}
static void fixture_close(fixture* f) {
    sheen_grid_destroy(f->grid);
    sheen_execution_destroy(f->exec);
    sheen_instance_destroy(f->inst);
    sheen_shader_destroy(f->shader);
    sheen_context_destroy(f->ctx);
    memset(f, 0, sizeof *f);
}

/* A host datum per name: user:gain is 2.5, user:look is "wet"; no others. */
static int query_user(void* user, const char* kind, const char* name, sheen_value* value) {
    (void)user;
    if (strcmp(kind, "attribute") == 0 && strcmp(name, "user:gain") == 0) {
        float gain = 2.5f;
        sheen_value_set_floats(value, &gain, 1);
        return 1;
    }
    if (strcmp(kind, "option") == 0 && strcmp(name, "user:look") == 0) {
        const char* look = "wet";
        sheen_value_set_strings(value, &look, 1);
        return 1;
    }
    return 0;
}
static void clip_1_11(void* user, float* near_plane, float* far_plane) {
    (void)user;
    *near_plane = 1;
    *far_plane = 11;
}

/* The query and clipping callbacks, and the default host's answers where
 * the callback has none. */
static void test_host_data(void) {
    sheen_host host;
    memset(&host, 0, sizeof host);
    host.query = query_user;
    host.clipping = clip_1_11;
    fixture f;
    CHECK(fixture_open(&f, &host, "data.sl",
                        "surface data(output varying float gain = -1, found = -1, wet = -1, none = -1, d = -1,\n"
                        "             sheen = -1) {\n"
                        "    float g = 0; string look = \"\", who = \"\";\n"
                        "    found = attribute(\"user:gain\", g);\n"
                        "    gain = g;\n"
                        "    wet = option(\"user:look\", look) * (look == \"wet\" ? 1 : 0);\n"
                        "    none = attribute(\"user:nothing\", g);\n"
                        "    d = depth(point(0, 0, 6));\n"
                        "    sheen = rendererinfo(\"renderer\", who) * (who == \"Sheen\" ? 1 : 0);\n"
                        "}\n",
                        1));
    sheen_context* ctx = f.ctx;
    CHECK(sheen_execution_run(ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    const char* names[] = {"found", "gain", "wet", "none", "d", "sheen"};
    const float want[] = {1, 2.5f, 1, 0, 0.5f, 1};
    const double tol[] = {1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6};
    check_one_point_outputs(ctx, f.exec, names, want, tol, 6);
    /* An image through OpenImageIO, and a write that cannot succeed. */
    const float pixels[2 * 2 * 3] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    CHECK(sheen_image_write(ctx, "c_api_test_image.exr", 2, 2, 3, pixels) == SHEEN_OK);
    CHECK(sheen_image_write(ctx, "no/such/folder/x.exr", 2, 2, 3, pixels) == SHEEN_ERR_FILE);
    CHECK(strlen(sheen_context_error(ctx)) > 0);
    CHECK(sheen_image_write(ctx, "x.exr", 0, 2, 3, pixels) == SHEEN_ERR_ARGUMENT);
    fixture_close(&f);
}

/* Every callback left NULL (host NULL): the defaults docs/c-api.md lists.
 * depth() between clipping planes 0.1 and 1000; "raster" of a 90-degree
 * camera onto 640 x 640 pixels, so (1, 0.5, 2) is at NDC (0.75, 0.375);
 * the ray queries as a host without rays: black, unoccluded, transparent. */
static void test_default_host(void) {
    fixture f;
    CHECK(fixture_open(&f, NULL, "defaults.sl",
                       "surface defaults(output varying float d = -1, rx = -1, ry = -1, occ = -1, tr = -1,\n"
                       "                 seen = -1) {\n"
                       "    d = depth(point(0, 0, 6));\n"
                       "    point p = transform(\"raster\", point(1, 0.5, 2));\n"
                       "    rx = xcomp(p); ry = ycomp(p);\n"
                       "    occ = occlusion(P, normal(0, 0, -1), 8);\n"
                       "    tr = comp(transmission(P, point(0, 0, 10)), 1);\n"
                       "    color c = trace(P, vector(0, 0, 1));\n"
                       "    seen = comp(c, 0);\n"
                       "}\n",
                       1));
    sheen_context* ctx = f.ctx;
    CHECK(sheen_execution_run(ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    const char* names[] = {"d", "rx", "ry", "occ", "tr", "seen"};
    const float want[] = {(6 - 0.1f) / (1000 - 0.1f), 480, 240, 0, 1, 0};
    const double tol[] = {1e-7, 1e-3, 1e-3, 0, 0, 0};
    check_one_point_outputs(ctx, f.exec, names, want, tol, 6);
    fixture_close(&f);
}

/* A scene of one plane at z = 2, facing -z, that the shaders' rays reach
 * through sheen_rays; trace sees it as (0.25, 0.5, 1), occlusion answers
 * 0.5 everywhere, transmission 0.3 through the plane. */
static int occlusion_calls = 0;
static float plane_distance(const float* o, const float* d, int count, int r) {
    float len = sqrtf(d[r] * d[r] + d[count + r] * d[count + r] + d[2 * count + r] * d[2 * count + r]);
    float dz = d[2 * count + r] / len, t = dz > 0 ? (2 - o[2 * count + r]) / dz : -1;
    return t > 0 ? t : SHEEN_RAY_MISS;
}
static void plane_intersect(void* user, int count, const float* o, const float* d, const sheen_ray_options* opt,
                            float* distance, float* P, float* N) {
    (void)user;
    (void)opt;
    for (int r = 0; r < count; ++r) {
        float len = sqrtf(d[r] * d[r] + d[count + r] * d[count + r] + d[2 * count + r] * d[2 * count + r]);
        distance[r] = plane_distance(o, d, count, r);
        for (int c = 0; c < 3; ++c) {
            P[c * count + r] = distance[r] < SHEEN_RAY_MISS ? o[c * count + r] + d[c * count + r] / len * distance[r] : 0;
            N[c * count + r] = c == 2 ? -1.f : 0.f;
        }
    }
}
static void plane_trace(void* user, int count, const float* o, const float* d, const sheen_ray_options* opt,
                        float* distance, float* rgb) {
    const float seen[3] = {0.25f, 0.5f, 1};
    (void)user;
    (void)opt;
    for (int r = 0; r < count; ++r) {
        distance[r] = plane_distance(o, d, count, r);
        for (int c = 0; c < 3; ++c) rgb[c * count + r] = distance[r] < SHEEN_RAY_MISS ? seen[c] : 0;
    }
}
static void half_occluded(void* user, int count, const float* P, const float* N, const sheen_ray_options* opt,
                          float* occluded) {
    (void)user;
    (void)P;
    (void)N;
    if (opt->samples == 16) ++occlusion_calls;
    for (int r = 0; r < count; ++r) occluded[r] = 0.5f;
}
static void through_plane(void* user, int count, const float* from, const float* span, const sheen_ray_options* opt,
                          float* rgb) {
    (void)user;
    (void)opt;
    for (int r = 0; r < count; ++r)
        for (int c = 0; c < 3; ++c)
            rgb[c * count + r] = from[2 * count + r] < 2 && from[2 * count + r] + span[2 * count + r] > 2 ? 0.3f : 1.f;
}

static void test_rays(void) {
    sheen_rays rays;
    memset(&rays, 0, sizeof rays);
    rays.intersect = plane_intersect;
    rays.trace = plane_trace;
    rays.occlusion = half_occluded;
    rays.transmission = through_plane;
    sheen_host host;
    memset(&host, 0, sizeof host);
    host.rays = &rays;
    fixture f;
    CHECK(fixture_open(&f, &host, "rays.sl",
                        "surface rays(output varying float d = 0, hz = 0, o = 0, tr = 0, tn = 0, gh = 0, gi = 0, gc = 0;\n"
                        "             output varying color c = 0, cm = 0) {\n"
                        "    point Ph = 0; normal Nh = 0;\n"
                        "    d = rayhittest(P, vector(0, 0, 1), Ph, Nh);\n"
                        "    hz = zcomp(Ph);\n"
                        "    c = trace(P, vector(0, 0, 1));\n"
                        "    cm = trace(P, vector(0, 0, -1));\n"
                        "    o = occlusion(P, vector(0, 0, 1), 16);\n"
                        "    tr = comp(transmission(P, P + vector(0, 0, 3)), 0);\n"
                        "    tn = comp(transmission(P, P + vector(0, 0, 0.5)), 0);\n"
                        "    vector dir = 0; color seen = 0;\n"
                        "    gather(\"\", P, vector(0, 0, 1), 0.2, 8, \"ray:direction\", dir, \"surface:Ci\", seen) {\n"
                        "        gh += 1;\n"
                        "        gi += acos(normalize(dir) . vector(0, 0, 1)) <= 0.2001 ? 1 : 0;\n"
                        "        gc += comp(seen, 2);\n"
                        "    }\n"
                        "}\n",
                        2));
    sheen_context* ctx = f.ctx;
    sheen_execution* exec = f.exec;
    const float P[6] = {0, 1, 0, 1, 1, 0}; /* (0, 0, 1) and (1, 1, 0) as planes */
    CHECK(sheen_grid_set_varying(ctx, f.grid, "P", P, 3) == SHEEN_OK);
    CHECK(sheen_execution_run(ctx, exec, f.grid, NULL) == SHEEN_OK);
    /* gather: 8 rays in the 0.2-radian cone, each hitting the plane that trace sees blue. */
    const char* names[] = {"d", "hz", "o", "tr", "tn", "gh", "gi", "gc"};
    const float want[8][2] = {{1, 2}, {2, 2}, {0.5f, 0.5f}, {0.3f, 0.3f}, {1, 1}, {8, 8}, {8, 8}, {8, 8}};
    for (int k = 0; k < 8; ++k) check_float_output(ctx, exec, names[k], want[k], 2, 1e-5);
    float c[6], cm[6];
    CHECK(sheen_execution_output(ctx, exec, "c", c, 6, NULL) == SHEEN_OK);
    CHECK(sheen_execution_output(ctx, exec, "cm", cm, 6, NULL) == SHEEN_OK);
    CHECK(c[0] == 0.25f && c[1] == 0.25f && c[2] == 0.5f && c[3] == 0.5f && c[4] == 1 && c[5] == 1);
    CHECK(cm[0] == 0 && cm[2] == 0 && cm[4] == 0);
    CHECK(occlusion_calls == 1); /* one call for the grid, with its samples */
    fixture_close(&f);
}

/* ---- textures ---- */

/* "ramp" is the host's procedural map: channel 0 is s + 2t, channel 1 is
 * s t, channel 2 the point's blur plus the call's fill (to show they
 * arrive). "sky" (environment) is x + 10 y of the direction; "lamp"
 * (shadow) the point's z plus the call's bias. "unreadable" fails; any
 * other name is OpenImageIO's. */
static float ramp_channel(int channel, const sheen_texture_points* p, const sheen_texture_options* o, int i) {
    float s = p->s[i], t = p->t[i];
    if (channel == 0) return s + 2 * t;
    if (channel == 1) return s * t;
    return (p->sblur ? p->sblur[i] : 0) + o->fill;
}
static int lookups = 0;
static int host_texture(void* user, const char* file, const sheen_texture_options* o, const sheen_texture_points* p,
                        int nchannels, float* out) {
    (void)user;
    if (strcmp(file, "unreadable") == 0) return SHEEN_LOOKUP_FAILED;
    if (strcmp(file, "ramp") != 0) return SHEEN_LOOKUP_DEFAULT;
    ++lookups;
    for (int c = 0; c < nchannels; ++c)
        for (int i = 0; i < p->count; ++i) out[c * p->count + i] = ramp_channel(o->first_channel + c, p, o, i);
    return SHEEN_LOOKUP_OK;
}
static int host_environment(void* user, const char* file, const sheen_texture_options* o,
                            const sheen_texture_points* p, int nchannels, float* out) {
    (void)user, (void)o;
    if (strcmp(file, "sky") != 0 || nchannels != 1) return SHEEN_LOOKUP_DEFAULT;
    for (int i = 0; i < p->count; ++i) out[i] = p->p[0][i] + 10 * p->p[1][i];
    return SHEEN_LOOKUP_OK;
}
static int host_shadow(void* user, const char* file, const sheen_texture_options* o, const sheen_texture_points* p,
                       int nchannels, float* out) {
    (void)user, (void)nchannels;
    if (strcmp(file, "lamp") != 0) return SHEEN_LOOKUP_DEFAULT;
    for (int i = 0; i < p->count; ++i) out[i] = p->p[2][i] + o->bias;
    return SHEEN_LOOKUP_OK;
}
static int host_info(void* user, const char* file, const char* name, sheen_value* value) {
    (void)user;
    if (strcmp(file, "ramp") != 0) return SHEEN_LOOKUP_DEFAULT;
    if (strcmp(name, "resolution") != 0) return SHEEN_LOOKUP_FAILED;
    float res[2] = {64, 32};
    sheen_value_set_floats(value, res, 2);
    return SHEEN_LOOKUP_OK;
}
static int texture_warnings = 0;
static void count_texture_warning(void* user, const char* file, int line, const char* message) {
    (void)user, (void)file, (void)line;
    if (strstr(message, "unreadable")) ++texture_warnings;
}

/* texture(), environment(), shadow() and textureinfo() through the
 * callbacks, against the maps' formulas; a failed lookup's fill value; and
 * a map the host leaves to OpenImageIO (a constant image written here,
 * clamped at its edges, so that any filter gives its value). */
static void test_textures(void) {
    sheen_textures tex = {NULL, host_texture, host_environment, host_shadow, host_info};
    sheen_host host;
    memset(&host, 0, sizeof host);
    host.textures = &tex;
    host.warning = count_texture_warning;
    enum { n = 4 };
    fixture f;
    CHECK(fixture_open(&f, &host, "tex.sl",
                        "surface tex(output varying float r = -1, g = -1, b = -1, second = -1, sky = -1, lamp = -1,\n"
                        "            res = -1, bad = -1, file = -1) {\n"
                        "    color c = texture(\"ramp\", s, t, \"blur\", 0.25, \"fill\", 0.5);\n"
                        "    r = comp(c, 0); g = comp(c, 1); b = comp(c, 2);\n"
                        "    second = float texture(\"ramp\"[1], s, t);\n"
                        "    sky = float environment(\"sky\", vector(s, t, 1));\n"
                        "    lamp = shadow(\"lamp\", P, \"bias\", 0.125);\n"
                        "    uniform float wh[2] = {0, 0};\n"
                        "    if (textureinfo(\"ramp\", \"resolution\", wh) == 1) res = wh[0] + wh[1];\n"
                        "    bad = float texture(\"unreadable\", s, t, \"fill\", 0.75);\n"
                        "    file = float texture(\"c_api_test_grey.exr\", s, t, \"wrap\", \"clamp\");\n"
                        "}\n",
                        n));
    sheen_context* ctx = f.ctx;
    sheen_execution* exec = f.exec;
    float grey[4 * 3];
    for (int i = 0; i < 12; ++i) grey[i] = 0.375f;
    CHECK(sheen_image_write(ctx, "c_api_test_grey.exr", 2, 2, 3, grey) == SHEEN_OK);
    float S[n] = {0.1f, 0.3f, 0.6f, 0.9f}, T[n] = {0.2f, 0.4f, 0.5f, 0.7f}, P[3 * n];
    for (int i = 0; i < n; ++i) P[i] = S[i], P[n + i] = T[i], P[2 * n + i] = 1 + (float)i;
    CHECK(sheen_grid_set_varying(ctx, f.grid, "s", S, 1) == SHEEN_OK);
    CHECK(sheen_grid_set_varying(ctx, f.grid, "t", T, 1) == SHEEN_OK);
    CHECK(sheen_grid_set_varying(ctx, f.grid, "P", P, 3) == SHEEN_OK);
    CHECK(sheen_execution_run(ctx, exec, f.grid, NULL) == SHEEN_OK);
    float want[8][n];
    for (int i = 0; i < n; ++i) {
        want[0][i] = S[i] + 2 * T[i];
        want[1][i] = S[i] * T[i];
        want[2][i] = 0.25f + 0.5f;
        want[3][i] = S[i] * T[i];
        want[4][i] = S[i] + 10 * T[i];
        want[5][i] = 1 + (float)i + 0.125f;
        want[6][i] = 96;
        want[7][i] = 0.75f;
    }
    const char* names[8] = {"r", "g", "b", "second", "sky", "lamp", "res", "bad"};
    for (int k = 0; k < 8; ++k) check_float_output(ctx, exec, names[k], want[k], n, 1e-6);
    float grey_at[n] = {0.375f, 0.375f, 0.375f, 0.375f};
    check_float_output(ctx, exec, "file", grey_at, n, 1e-6);
    CHECK(lookups == 2 && texture_warnings == 1);
    fixture_close(&f);
}

/* A current_to callback that knows "lamp" and falls back on the default
 * spaces for the rest, with sheen_context_default_space. */
static sheen_context* space_ctx = NULL;
static int lamp_space(void* user, const char* space, float m[16]) {
    (void)user;
    if (strcmp(space, "lamp") != 0) return sheen_context_default_space(space_ctx, space, m);
    for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 2.f : 0.f; /* scale by 2 */
    m[15] = 1;
    return 1;
}
static void test_spaces(void) {
    sheen_host host;
    memset(&host, 0, sizeof host);
    host.current_to = lamp_space;
    fixture f;
    CHECK(fixture_open(&f, &host, "spaces.sl",
                       "surface spaces(output varying float lz = -1, wz = -1) {\n"
                       "    lz = zcomp(transform(\"lamp\", point(1, 1, 1)));\n"
                       "    wz = zcomp(transform(\"world\", point(1, 1, 1)));\n"
                       "}\n",
                       1));
    space_ctx = f.ctx;
    float shift[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3, 1}; /* z + 3 */
    CHECK(sheen_context_set_space(space_ctx, "world", shift) == SHEEN_OK);
    float m[16];
    CHECK(sheen_context_default_space(space_ctx, "world", m) == 1 && m[14] == 3);
    CHECK(sheen_context_default_space(space_ctx, "nosuch", m) == 0);
    CHECK(sheen_execution_run(space_ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    float two = 2, four = 4;
    check_float_output(space_ctx, f.exec, "lz", &two, 1, 0);
    check_float_output(space_ctx, f.exec, "wz", &four, 1, 0);
    fixture_close(&f);
    space_ctx = NULL;
}

/* Parameters of every kind: a string, arrays of floats and of colours
 * (every component of every element, in order), and varying ones as planes
 * of the points; a wrong count or a uniform parameter given per point is
 * an argument error. */
static void test_params(void) {
    enum { n = 2 };
    fixture f;
    CHECK(fixture_open(&f, NULL, "params.sl",
                       "surface params(string name = \"a\"; float k[3] = {0, 0, 0}; color tint[2] = {0, 0};\n"
                       "               varying float w = 0; varying color vc = 0;\n"
                       "               output varying float o = 0, named = 0, blue = 0, green = 0) {\n"
                       "    o = k[0] + 10 * k[1] + 100 * k[2] + w;\n"
                       "    named = name == \"key\" ? 1 : 0;\n"
                       "    blue = comp(tint[1], 2);\n"
                       "    green = comp(vc, 1);\n"
                       "}\n",
                       n));
    sheen_context* ctx = f.ctx;
    const float k[3] = {1, 2, 3}, tint[6] = {0, 0, 0, 0.25f, 0.5f, 0.75f};
    const float w[n] = {0.5f, 0.25f}, vc[3 * n] = {9, 9, 4, 5, 9, 9}; /* planes: r of both points, then g, then b */
    const char* name = "key";
    CHECK(sheen_instance_set_floats(ctx, f.inst, "k", k, 3) == SHEEN_OK);
    CHECK(sheen_instance_set_floats(ctx, f.inst, "k", k, 2) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_instance_set_floats(ctx, f.inst, "tint", tint, 6) == SHEEN_OK);
    CHECK(sheen_instance_set_strings(ctx, f.inst, "name", &name, 1) == SHEEN_OK);
    CHECK(sheen_instance_set_strings(ctx, f.inst, "k", &name, 1) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_instance_set_varying(ctx, f.inst, "w", w, n) == SHEEN_OK);
    CHECK(sheen_instance_set_varying(ctx, f.inst, "vc", vc, n) == SHEEN_OK);
    CHECK(sheen_instance_set_varying(ctx, f.inst, "name", w, n) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_instance_set_varying(ctx, f.inst, "k", k, 1) == SHEEN_ERR_ARGUMENT); /* uniform */
    CHECK(sheen_execution_run(ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    const float o[n] = {321.5f, 321.25f}, named[n] = {1, 1}, blue[n] = {0.75f, 0.75f}, green[n] = {4, 5};
    check_float_output(ctx, f.exec, "o", o, n, 0);
    check_float_output(ctx, f.exec, "named", named, n, 0);
    check_float_output(ctx, f.exec, "blue", blue, n, 0);
    check_float_output(ctx, f.exec, "green", green, n, 0);
    fixture_close(&f);
}

/* The list of an execution's outputs (their types, sizes and storage), a
 * uniform output read as its one value, string outputs, and object code
 * loaded from its text. */
static void test_outputs(void) {
    enum { n = 3 };
    fixture f;
    CHECK(fixture_open(&f, NULL, "outs.sl",
                       "surface outs(string name = \"key\";\n"
                       "             output uniform float k = 0; output varying color c = 0;\n"
                       "             output uniform string tag = \"\"; output varying string side = \"\";\n"
                       "             output uniform float pair[2] = {0, 0}) {\n"
                       "    k = 7; c = color(u, 2 * u, 3 * u); tag = concat(name, \"!\");\n"
                       "    side = u > 0.5 ? \"right\" : \"left\"; pair[1] = 5;\n"
                       "    Oi = 1;\n"
                       "}\n",
                       n));
    sheen_context* ctx = f.ctx;
    const float u[n] = {0.25f, 0.5f, 1};
    CHECK(sheen_grid_set_varying(ctx, f.grid, "u", u, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    /* The declared order: the output parameters, then the globals written (Oi). */
    const char* names[] = {"k", "c", "tag", "side", "pair", "Oi"};
    const char* types[] = {"float", "color", "string", "string", "float", "color"};
    const int comps[] = {1, 3, 1, 1, 2, 3}, arraylen[] = {0, 0, 0, 0, 2, 0};
    CHECK(sheen_execution_output_count(f.exec) == 6);
    for (int k = 0; k < 6 && k < sheen_execution_output_count(f.exec); ++k) {
        sheen_output_info o;
        CHECK(sheen_execution_output_info(f.exec, k, &o) == SHEEN_OK);
        CHECK(strcmp(o.name, names[k]) == 0 && strcmp(o.type, types[k]) == 0);
        CHECK(o.comps == comps[k] && o.arraylen == arraylen[k]);
        /* c and side vary with u, and Oi is a global's plane; k, tag and pair are uniform by declaration. */
        CHECK(o.varying == (k == 1 || k == 3 || k == 5));
    }
    sheen_output_info none;
    CHECK(sheen_execution_output_info(f.exec, 6, &none) == SHEEN_ERR_ARGUMENT);
    /* A uniform output: repeated for every point, or its one value alone. */
    float k_all[n], k_one = 0, pair[2] = {0, 0}, c_one[3];
    CHECK(sheen_execution_output(ctx, f.exec, "k", k_all, n, NULL) == SHEEN_OK && k_all[0] == 7 && k_all[n - 1] == 7);
    CHECK(sheen_execution_output(ctx, f.exec, "k", &k_one, 1, NULL) == SHEEN_OK && k_one == 7);
    CHECK(sheen_execution_output(ctx, f.exec, "pair", pair, 2, NULL) == SHEEN_OK && pair[0] == 0 && pair[1] == 5);
    CHECK(sheen_execution_output(ctx, f.exec, "c", c_one, 3, NULL) == SHEEN_ERR_ARGUMENT); /* varying: all points */
    float c[3 * n];
    CHECK(sheen_execution_output(ctx, f.exec, "c", c, 3 * n, NULL) == SHEEN_OK);
    for (int i = 0; i < n; ++i) CHECK(c[i] == u[i] && c[n + i] == 2 * u[i] && c[2 * n + i] == 3 * u[i]);
    /* Strings: planes of the points, or a uniform one's value alone. */
    const char* side[n] = {NULL, NULL, NULL};
    const char* tag = NULL;
    int elements = 0;
    CHECK(sheen_execution_output_strings(ctx, f.exec, "side", side, n, &elements) == SHEEN_OK && elements == 1);
    CHECK(strcmp(side[0], "left") == 0 && strcmp(side[1], "left") == 0 && strcmp(side[2], "right") == 0);
    CHECK(sheen_execution_output_strings(ctx, f.exec, "tag", &tag, 1, NULL) == SHEEN_OK && strcmp(tag, "key!") == 0);
    CHECK(sheen_execution_output_strings(ctx, f.exec, "side", side, 1, NULL) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_execution_output_strings(ctx, f.exec, "k", side, n, NULL) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_execution_output(ctx, f.exec, "tag", k_all, n, NULL) == SHEEN_ERR_ARGUMENT);
    /* sltell --json's document, and the object code loaded back from its text. */
    const char* info = sheen_shader_info_json(f.shader);
    CHECK(strstr(info, "\"parameters\"") != NULL && strstr(info, "\"needs\"") != NULL);
    CHECK(strstr(info, "\"key\"") != NULL); /* name's default */
    sheen_shader* again = NULL;
    CHECK(sheen_shader_load_text(ctx, sheen_shader_object_text(f.shader), &again) == SHEEN_OK);
    CHECK(again != NULL && strcmp(sheen_shader_name(again), "outs") == 0);
    CHECK(again != NULL && strcmp(sheen_shader_object_text(again), sheen_shader_object_text(f.shader)) == 0);
    sheen_shader_destroy(again);
    again = NULL;
    CHECK(sheen_shader_load_text(ctx, "no object code", &again) == SHEEN_ERR_FILE && again == NULL);
    CHECK(sheen_shader_load_text(ctx, NULL, &again) == SHEEN_ERR_ARGUMENT);
    fixture_close(&f);
}

/* tan at its worst argument for fast mode (docs/numerics/math.md: 3.8 to
 * 4.6 ULP there, precise 0.5): precise mode within 1 ULP of libm's double
 * tan, fast mode a different float within its published 5 ULP. */
static float tan_in_mode(sheen_math math) {
    fixture f;
    float x = -695.737244f, got = 0;
    CHECK(fixture_open_math(&f, NULL, math, "tan.sl", "surface t(output varying float o = 0) { o = tan(u); }", 1));
    CHECK(sheen_grid_set_varying(f.ctx, f.grid, "u", &x, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    CHECK(sheen_execution_output(f.ctx, f.exec, "o", &got, 1, NULL) == SHEEN_OK);
    fixture_close(&f);
    return got;
}
static void test_math_mode(void) {
    double exact = tan((double)-695.737244f);
    double ulp = nextafterf((float)exact, INFINITY) - (float)exact;
    float precise = tan_in_mode(SHEEN_MATH_PRECISE), fast = tan_in_mode(SHEEN_MATH_FAST);
    CHECK(fabs(precise - exact) <= ulp);
    CHECK(fast != precise && fabs(fast - exact) <= 5 * ulp);
    sheen_context* ctx = NULL;
    CHECK(sheen_context_create(NULL, &ctx) == SHEEN_OK);
    CHECK(sheen_context_set_math(ctx, (sheen_math)7) == SHEEN_ERR_ARGUMENT);
    sheen_context_destroy(ctx);
}

/* An image read back through OpenImageIO, and one that is not there. */
static void test_image_read(void) {
    sheen_context* ctx = NULL;
    CHECK(sheen_context_create(NULL, &ctx) == SHEEN_OK);
    const float pixels[3 * 2 * 2] = {0.5f, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 0.25f}; /* 3 x 2, two channels */
    CHECK(sheen_image_write(ctx, "c_api_test_read.exr", 3, 2, 2, pixels) == SHEEN_OK);
    sheen_image* image = NULL;
    CHECK(sheen_image_read(ctx, "c_api_test_read.exr", &image) == SHEEN_OK);
    int w = 0, h = 0, channels = 0;
    sheen_image_size(image, &w, &h, &channels);
    CHECK(w == 3 && h == 2 && channels == 2);
    const float* got = sheen_image_pixels(image);
    CHECK(got != NULL && memcmp(got, pixels, sizeof pixels) == 0);
    sheen_image_destroy(image);
    image = NULL;
    CHECK(sheen_image_read(ctx, "no/such/image.exr", &image) == SHEEN_ERR_FILE && image == NULL);
    CHECK(strstr(sheen_context_error(ctx), "no/such/image.exr") != NULL);
    sheen_context_destroy(ctx);
}

/* A plugin shadeop found through sheen_set_plugin_path (testops: scaleby). */
static void test_plugin_path(const char* folder) {
    const char* src = "surface plug(output varying float o = -1) { o = scaleby(u, 3); }\n";
    fixture f;
    CHECK(sheen_set_plugin_path(NULL, 0) == SHEEN_OK);
    CHECK(!fixture_open(&f, NULL, "plug.sl", src, 2) && f.shader == NULL);
    CHECK(sheen_diagnostic_count(f.ctx) >= 1);
    fixture_close(&f);
    CHECK(sheen_set_plugin_path(&folder, 1) == SHEEN_OK);
    CHECK(fixture_open(&f, NULL, "plug.sl", src, 2));
    CHECK(sheen_set_plugin_path(NULL, 1) == SHEEN_ERR_ARGUMENT);
    float u[2] = {0.5f, 2};
    CHECK(sheen_grid_set_varying(f.ctx, f.grid, "u", u, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    float want[2] = {1.5f, 6};
    check_float_output(f.ctx, f.exec, "o", want, 2, 0);
    fixture_close(&f);
}

/* printf reaches the print callback, a run-time error the error one, with the source line. */
static void test_prints_and_errors(void) {
    enum { n = 4 };
    sheen_host host;
    memset(&host, 0, sizeof host);
    host.print = count_print;
    host.error = count_error;
    fixture f;
    CHECK(fixture_open(&f, &host, "err.sl",
                       "surface e(output varying float o = 0) {\n  float a[2] = {1, 2}; o = a[u * 10]; printf(\"%f\\n\", u);\n}\n",
                       n));
    float u[n] = {0, 0.05f, 0.5f, 0.9f};
    CHECK(sheen_grid_set_varying(f.ctx, f.grid, "u", u, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_ERR_RUNTIME);
    CHECK(errors >= 1 && printed == n); /* one message per index out of range; a print per point */
    fixture_close(&f);
}

/* A view of the caller's planes (sheen_grid_bind_varying): no copy, so a
 * value changed between runs is what the next run reads. */
static void test_bind_varying(void) {
    enum { n = 4 };
    fixture f;
    CHECK(fixture_open(&f, NULL, "twice.sl", "surface twice(output varying float o = 0) { o = 2 * u; }", n));
    float uview[n] = {0.125f, 0.25f, 0.5f, 1}, o[n];
    CHECK(sheen_grid_bind_varying(f.ctx, f.grid, "u", uview, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    CHECK(sheen_execution_output(f.ctx, f.exec, "o", o, n, NULL) == SHEEN_OK && o[0] == 0.25f && o[3] == 2);
    uview[0] = 3;
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    CHECK(sheen_execution_output(f.ctx, f.exec, "o", o, n, NULL) == SHEEN_OK && o[0] == 6 && o[1] == 0.5f);
    CHECK(sheen_grid_bind_varying(f.ctx, f.grid, "u", NULL, 1) == SHEEN_ERR_ARGUMENT);
    fixture_close(&f);
}

/* Outputs bound to the caller's arrays (sheen_grid_bind_output): after a
 * run they hold its values with no sheen_execution_output call; a uniform
 * output holds its value at every point. */
static void test_bind_output(void) {
    enum { n = 4 };
    fixture f;
    CHECK(fixture_open(&f, NULL, "outs.sl",
                       "surface outs(output varying float o = 0; output uniform float k = 0) {\n"
                       "  o = 2 * u; k = 5; Ci = color(u, 0, 1);\n}\n",
                       n));
    float u[n] = {0.125f, 0.25f, 0.5f, 1}, o[n], k[n], ci[3 * n], wrong[n];
    CHECK(sheen_grid_bind_varying(f.ctx, f.grid, "u", u, 1) == SHEEN_OK);
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "o", o, 1) == SHEEN_OK);
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "k", k, 1) == SHEEN_OK);
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "Ci", ci, 3) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    for (int i = 0; i < n; ++i) {
        CHECK(o[i] == 2 * u[i] && k[i] == 5);
        CHECK(ci[i] == u[i] && ci[n + i] == 0 && ci[2 * n + i] == 1);
    }
    u[3] = 4; /* read in place: the next run sees it */
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK && o[3] == 8);
    /* A color bound as one plane: the run says what it needs. */
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "Ci", wrong, 1) == SHEEN_OK);
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_ERR_ARGUMENT);
    CHECK(strstr(sheen_context_error(f.ctx), "output 'Ci' needs 3 values per point") != NULL);
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "Ci", NULL, 0) == SHEEN_OK); /* unbound */
    CHECK(sheen_execution_run(f.ctx, f.exec, f.grid, NULL) == SHEEN_OK);
    CHECK(sheen_grid_bind_output(f.ctx, f.grid, "o", o, 0) == SHEEN_ERR_ARGUMENT);
    fixture_close(&f);
}

int main(int argc, char** argv) {
    const char* stdlib = argc > 1 ? argv[1] : "stdlib";
    char path[4096];
    CHECK(sheen_api_version() == SHEEN_API_VERSION);
    CHECK(strlen(sheen_version_string()) > 0);
    /* Every status has its own words; a call without a context has only those. */
    CHECK(strstr(sheen_status_string(SHEEN_ERR_ARGUMENT), "argument") != NULL);
    CHECK(strstr(sheen_status_string(SHEEN_ERR_COMPILE), "compile") != NULL);
    CHECK(strstr(sheen_status_string(SHEEN_ERR_FILE), "file") != NULL);
    CHECK(strstr(sheen_status_string(SHEEN_ERR_RUNTIME), "run-time") != NULL);
    CHECK(strcmp(sheen_status_string(SHEEN_OK), "success") == 0);
    CHECK(strcmp(sheen_status_string((sheen_status)99), "unknown status") == 0);
    CHECK(sheen_context_create(NULL, NULL) == SHEEN_ERR_ARGUMENT);

    sheen_context* ctx = NULL;
    CHECK(sheen_context_create(NULL, &ctx) == SHEEN_OK);

    /* A compile error: the diagnostics name the file, line and column. */
    sheen_shader* bad = NULL;
    CHECK(sheen_compile(ctx, "bad.sl", "surface b() {\n  Ci = nosuch;\n}\n", NULL, &bad) == SHEEN_ERR_COMPILE);
    CHECK(bad == NULL);
    CHECK(sheen_diagnostic_count(ctx) == 1);
    sheen_diagnostic d;
    CHECK(sheen_diagnostic_get(ctx, 0, &d) == SHEEN_OK);
    CHECK(strcmp(d.file, "bad.sl") == 0 && d.line == 2 && d.column == 8 && d.severity == SHEEN_ERROR);
    CHECK(strstr(d.message, "nosuch") != NULL);
    CHECK(strstr(sheen_context_error(ctx), "bad.sl:2:8: error") != NULL);
    CHECK(sheen_diagnostic_get(ctx, 1, &d) == SHEEN_ERR_ARGUMENT);

    /* plastic from a file, with defines and an include path given. */
    const char* defines[] = {"UNUSED=1"};
    sheen_compile_options opt = {NULL, 0, defines, 1, 2};
    snprintf(path, sizeof path, "%s/plastic.sl", stdlib);
    sheen_shader* plastic = NULL;
    CHECK(sheen_compile(ctx, path, NULL, &opt, &plastic) == SHEEN_OK);
    CHECK(strcmp(sheen_shader_name(plastic), "plastic") == 0 && strcmp(sheen_shader_kind(plastic), "surface") == 0);
    CHECK(sheen_shader_param_count(plastic) == 5);
    sheen_param_info p;
    CHECK(sheen_shader_param(plastic, 4, &p) == SHEEN_OK);
    CHECK(strcmp(p.name, "specularcolor") == 0 && strcmp(p.type, "color") == 0 && !p.output && !p.varying);
    CHECK(strstr(sheen_shader_needs_json(plastic), "\"calls_lights\":true") != NULL);
    CHECK(strncmp(sheen_shader_object_text(plastic), "sheen", 5) == 0 || strlen(sheen_shader_object_text(plastic)) > 100);

    /* A point light, its shader space moved to z = -2 (current to shader: z + 2). */
    snprintf(path, sizeof path, "%s/pointlight.sl", stdlib);
    sheen_shader* point = NULL;
    CHECK(sheen_compile(ctx, path, NULL, NULL, &point) == SHEEN_OK);
    sheen_instance* light = NULL;
    CHECK(sheen_instance_create(ctx, point, &light) == SHEEN_OK);
    float intensity = 4;
    CHECK(sheen_instance_set_floats(ctx, light, "intensity", &intensity, 1) == SHEEN_OK);
    CHECK(sheen_instance_set_floats(ctx, light, "nosuch", &intensity, 1) == SHEEN_ERR_ARGUMENT);
    CHECK(strstr(sheen_context_error(ctx), "nosuch") != NULL);
    float space[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 2, 1};
    sheen_lights* lights = NULL;
    CHECK(sheen_lights_create(ctx, &lights) == SHEEN_OK);
    CHECK(sheen_lights_add(ctx, lights, light, space) == SHEEN_OK);

    /* matte-like plastic (Ks 0) on a 4 x 1 batch at z = 1 facing the eye. */
    sheen_instance* surf = NULL;
    CHECK(sheen_instance_create(ctx, plastic, &surf) == SHEEN_OK);
    float ks = 0, kd = 1;
    CHECK(sheen_instance_set_floats(ctx, surf, "Ks", &ks, 1) == SHEEN_OK);
    CHECK(sheen_instance_set_floats(ctx, surf, "Kd", &kd, 1) == SHEEN_OK);
    CHECK(sheen_instance_specialize(ctx, surf) == SHEEN_OK);
    enum { n = 4 };
    sheen_grid* grid = NULL;
    CHECK(sheen_batch_create(ctx, n, &grid) == SHEEN_OK);
    float P[3 * n], N[3 * n];
    for (int i = 0; i < n; ++i) {
        P[i] = (float)i * 0.5f, P[n + i] = 0, P[2 * n + i] = 1;
        N[i] = 0, N[n + i] = 0, N[2 * n + i] = -1;
    }
    float white[3] = {1, 1, 1};
    CHECK(sheen_grid_set_varying(ctx, grid, "P", P, 3) == SHEEN_OK);
    CHECK(sheen_grid_set_varying(ctx, grid, "I", P, 3) == SHEEN_OK);
    CHECK(sheen_grid_set_varying(ctx, grid, "N", N, 3) == SHEEN_OK);
    CHECK(sheen_grid_set_varying(ctx, grid, "Ng", N, 3) == SHEEN_OK);
    CHECK(sheen_grid_set_uniform(ctx, grid, "Cs", white, 3) == SHEEN_OK);
    CHECK(sheen_grid_set_uniform(ctx, grid, "Os", white, 3) == SHEEN_OK);
    sheen_execution* exec = NULL;
    CHECK(sheen_execution_create(ctx, surf, &exec) == SHEEN_OK);
    CHECK(sheen_execution_run(ctx, exec, grid, lights) == SHEEN_OK);
    int comps = 0;
    CHECK(sheen_execution_output(ctx, exec, "Ci", NULL, 0, &comps) == SHEEN_OK && comps == 3);
    float Ci[3 * n];
    CHECK(sheen_execution_output(ctx, exec, "Ci", Ci, 2, &comps) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_execution_output(ctx, exec, "Ci", Ci, 3 * n, &comps) == SHEEN_OK);
    for (int i = 0; i < n; ++i) {
        /* The light at (0, 0, -2): L = (-x, 0, -3), Cl = 4 / |L|^2, diffuse = Cl * 3 / |L|. */
        double x = i * 0.5, l2 = x * x + 9, want = 4 / l2 * 3 / sqrt(l2);
        CHECK(fabs(Ci[i] - want) < 1e-6 && fabs(Ci[2 * n + i] - want) < 1e-6);
    }
    CHECK(sheen_execution_run(ctx, exec, grid, NULL) == SHEEN_OK);
    CHECK(sheen_execution_output(ctx, exec, "Ci", Ci, 3 * n, &comps) == SHEEN_OK && Ci[0] == 0);

    /* Object files round-trip; NULL handles are argument errors, not crashes. */
    CHECK(sheen_shader_write(ctx, plastic, "c_api_test_plastic.slo") == SHEEN_OK);
    sheen_shader* again = NULL;
    CHECK(sheen_shader_load(ctx, "c_api_test_plastic.slo", &again) == SHEEN_OK);
    CHECK(strcmp(sheen_shader_object_text(again), sheen_shader_object_text(plastic)) == 0);
    sheen_shader_destroy(again);
    CHECK(sheen_shader_load(ctx, "no/such.slo", &again) == SHEEN_ERR_FILE && again == NULL);
    CHECK(sheen_execution_run(ctx, NULL, grid, NULL) == SHEEN_ERR_ARGUMENT);
    CHECK(sheen_compile(NULL, "x", "", NULL, &again) == SHEEN_ERR_ARGUMENT);

    sheen_execution_destroy(exec);
    sheen_grid_destroy(grid);
    sheen_instance_destroy(surf);
    sheen_lights_destroy(lights);
    sheen_instance_destroy(light);
    sheen_shader_destroy(point);
    sheen_shader_destroy(plastic);
    sheen_context_destroy(ctx);
    test_prints_and_errors();
    test_bind_varying();
    test_bind_output();
    test_host_data();
    test_default_host();
    test_rays();
    test_textures();
    test_spaces();
    test_params();
    test_outputs();
    test_math_mode();
    test_image_read();
    if (argc > 2) test_plugin_path(argv[2]);
    else {
        ++failed;
        fprintf(stderr, "no plugin folder given: the plugin path is not tested\n");
    }
    printf("%d passed, %d failed\n", passed, failed);
    return failed != 0;
}
