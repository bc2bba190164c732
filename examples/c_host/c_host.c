/* A renderer's view of Sheen's C API (include/sheen/sheen.h), in C99:
 * compile plastic and pointlight, shade a grid that covers a unit sphere
 * seen from the camera under two point lights, write the picture, and check
 * the centre pixel against plastic's formula computed here.
 *
 *     c_host STDLIB_DIR OUT_IMAGE
 *
 * The grid is the image: W x H points over the square [-1.2, 1.2]^2 of
 * screen x, y. Inside the sphere's outline a point lies on its near side
 * (centre (0, 0, 5), radius 1, camera at the origin looking down +z);
 * outside, on a wall at z = 7. */
#include <sheen/sheen.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 96, H = 96, NPTS = W * H };

static int check(sheen_context* ctx, sheen_status status, const char* what) {
    if (status == SHEEN_OK) return 1;
    fprintf(stderr, "c_host: %s failed: %s\n", what, sheen_context_error(ctx));
    return 0;
}

/* The sphere's geometry, as component planes (x of every point, then y, then z). */
static void make_geometry(float* P, float* N) {
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            int k = j * W + i;
            float x = -1.2f + 2.4f * ((float)i + 0.5f) / W;
            float y = 1.2f - 2.4f * ((float)j + 0.5f) / H; /* row 0 at the top */
            float r2 = x * x + y * y;
            float z = r2 < 1 ? 5 - sqrtf(1 - r2) : 7;
            P[k] = x, P[NPTS + k] = y, P[2 * NPTS + k] = z;
            N[k] = r2 < 1 ? x : 0;
            N[NPTS + k] = r2 < 1 ? y : 0;
            N[2 * NPTS + k] = r2 < 1 ? z - 5 : -1;
        }
}

static sheen_instance* make_light(sheen_context* ctx, sheen_shader* shader, float x, float y, float z,
                                  float intensity) {
    sheen_instance* light = NULL;
    float from[3] = {x, y, z};
    if (!check(ctx, sheen_instance_create(ctx, shader, &light), "a light instance") ||
        !check(ctx, sheen_instance_set_floats(ctx, light, "from", from, 3), "the light's position") ||
        !check(ctx, sheen_instance_set_floats(ctx, light, "intensity", &intensity, 1), "the light's intensity"))
        return NULL;
    return light;
}

/* plastic's defaults (Ka 1, Kd .5, Ks .5, roughness .1, white) at one
 * point, under point lights of white light: what the centre pixel must be. */
static float plastic_at(const float p[3], const float n[3], const float lights[][4], int nlights) {
    float len = sqrtf(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    float V[3] = {-p[0] / len, -p[1] / len, -p[2] / len};
    float diffuse = 0, specular = 0;
    for (int l = 0; l < nlights; ++l) {
        float L[3] = {lights[l][0] - p[0], lights[l][1] - p[1], lights[l][2] - p[2]};
        float d2 = L[0] * L[0] + L[1] * L[1] + L[2] * L[2], d = sqrtf(d2);
        float Ln[3] = {L[0] / d, L[1] / d, L[2] / d};
        float ndotl = n[0] * Ln[0] + n[1] * Ln[1] + n[2] * Ln[2];
        if (ndotl <= 0) continue; /* outside the hemisphere around N */
        float Cl = lights[l][3] / d2;
        float Hv[3] = {Ln[0] + V[0], Ln[1] + V[1], Ln[2] + V[2]};
        float hl = sqrtf(Hv[0] * Hv[0] + Hv[1] * Hv[1] + Hv[2] * Hv[2]);
        float ndoth = (n[0] * Hv[0] + n[1] * Hv[1] + n[2] * Hv[2]) / hl;
        diffuse += Cl * ndotl;
        specular += Cl * powf(ndoth > 0 ? ndoth : 0, 1 / 0.1f);
    }
    return 0.5f * diffuse + 0.5f * specular; /* no ambient light */
}

int main(int argc, char** argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: c_host STDLIB_DIR OUT_IMAGE\n");
        return 2;
    }
    char path[4096];
    sheen_context* ctx = NULL;
    if (sheen_context_create(NULL, &ctx) != SHEEN_OK) return 1;
    sheen_shader *plastic = NULL, *pointlight = NULL;
    snprintf(path, sizeof path, "%s/plastic.sl", argv[1]);
    if (!check(ctx, sheen_compile(ctx, path, NULL, NULL, &plastic), "compiling plastic")) return 1;
    snprintf(path, sizeof path, "%s/pointlight.sl", argv[1]);
    if (!check(ctx, sheen_compile(ctx, path, NULL, NULL, &pointlight), "compiling pointlight")) return 1;

    /* Two lights: a key up and to the left, a dimmer fill to the right. */
    const float light_at[2][4] = {{-4, 4, 1, 30}, {4, 1, 3, 8}};
    sheen_lights* lights = NULL;
    sheen_instance* light_inst[2];
    if (!check(ctx, sheen_lights_create(ctx, &lights), "the light list")) return 1;
    for (int l = 0; l < 2; ++l) {
        light_inst[l] = make_light(ctx, pointlight, light_at[l][0], light_at[l][1], light_at[l][2], light_at[l][3]);
        if (!light_inst[l] || !check(ctx, sheen_lights_add(ctx, lights, light_inst[l], NULL), "adding a light"))
            return 1;
    }

    static float P[3 * NPTS], N[3 * NPTS], Ci[3 * NPTS], pixels[3 * NPTS];
    const float white[3] = {1, 1, 1};
    make_geometry(P, N);
    sheen_instance* surface = NULL;
    sheen_grid* grid = NULL;
    sheen_execution* exec = NULL;
    if (!check(ctx, sheen_instance_create(ctx, plastic, &surface), "the surface instance") ||
        !check(ctx, sheen_instance_specialize(ctx, surface), "specializing") ||
        !check(ctx, sheen_grid_create(ctx, W, H, &grid), "the grid") ||
        /* The host's own planes, read in place (plastic writes none of them), */
        !check(ctx, sheen_grid_bind_varying(ctx, grid, "P", P, 3), "P") ||
        !check(ctx, sheen_grid_bind_varying(ctx, grid, "I", P, 3), "I") || /* the eye is at the origin */
        !check(ctx, sheen_grid_bind_varying(ctx, grid, "N", N, 3), "N") ||
        !check(ctx, sheen_grid_bind_varying(ctx, grid, "Ng", N, 3), "Ng") ||
        !check(ctx, sheen_grid_set_uniform(ctx, grid, "Cs", white, 3), "Cs") ||
        !check(ctx, sheen_grid_set_uniform(ctx, grid, "Os", white, 3), "Os") ||
        /* and Ci shaded in the host's array: no copy in or out. */
        !check(ctx, sheen_grid_bind_output(ctx, grid, "Ci", Ci, 3), "Ci") ||
        !check(ctx, sheen_execution_create(ctx, surface, &exec), "the execution") ||
        !check(ctx, sheen_execution_run(ctx, exec, grid, lights), "shading"))
        return 1;

    /* Planes to interleaved pixels, and the picture. */
    for (int k = 0; k < NPTS; ++k)
        for (int c = 0; c < 3; ++c) pixels[3 * k + c] = Ci[c * NPTS + k];
    if (!check(ctx, sheen_image_write(ctx, argv[2], W, H, 3, pixels), "writing the image")) return 1;

    /* The pixel nearest the centre of the picture, against the formula. */
    int k = (H / 2) * W + W / 2;
    float p[3] = {P[k], P[NPTS + k], P[2 * NPTS + k]}, n[3] = {N[k], N[NPTS + k], N[2 * NPTS + k]};
    float want = plastic_at(p, n, light_at, 2), got = Ci[k];
    int ok = fabsf(got - want) <= 1e-5f * (1 + fabsf(want));
    printf("c_host: wrote %s (%dx%d); centre pixel %.6f, plastic's formula %.6f: %s\n", argv[2], W, H, got, want,
           ok ? "ok" : "MISMATCH");

    sheen_execution_destroy(exec);
    sheen_grid_destroy(grid);
    sheen_instance_destroy(surface);
    sheen_lights_destroy(lights);
    for (int l = 0; l < 2; ++l) sheen_instance_destroy(light_inst[l]);
    sheen_shader_destroy(pointlight);
    sheen_shader_destroy(plastic);
    sheen_context_destroy(ctx);
    return ok ? 0 : 1;
}
