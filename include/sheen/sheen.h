/* Sheen's C API: compile RenderMan shaders, inspect them, and shade grids
 * or batches of points under lights, from C99 or C++. docs/c-api.md.
 *
 * - Opaque handles, created by sheen_*_create (or compile/load) and freed
 *   by the matching sheen_*_destroy; destroying NULL does nothing.
 * - Every call that can fail returns a sheen_status; the message of the
 *   last failure on a context is sheen_context_error(ctx), that of a call
 *   without a context sheen_status_string(status). No C++ type or
 *   exception crosses this header.
 * - Arrays are caller-owned component planes: component c of point i of a
 *   value with `comps` floats per point is at [c * npoints + i].
 * - A context is used by one thread at a time; shaders (compiled code) may
 *   be shared by the instances and executions of several contexts.
 */
#ifndef SHEEN_SHEEN_H
#define SHEEN_SHEEN_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The version of this header; sheen_api_version() is the library's. */
#define SHEEN_API_VERSION 6 /* 2: sheen_host's query, clipping and rays, sheen_image_write; 3: sheen_grid_bind_varying;
                              4: sheen_host's textures, sheen_context_default_space, sheen_set_plugin_path;
                              5: sheen_shader_load_text, sheen_shader_info_json, sheen_context_set_math, the list
                                 of an execution's outputs and its string outputs, sheen_image_read;
                              6: sheen_status_string, sheen_grid_bind_output */

typedef enum sheen_status {
    SHEEN_OK = 0,
    SHEEN_ERR_ARGUMENT = 1, /* a NULL handle, an unknown name, a wrong count or type */
    SHEEN_ERR_COMPILE = 2,  /* the shader did not compile: see the diagnostics */
    SHEEN_ERR_FILE = 3,     /* a file could not be read or written, or is no object file */
    SHEEN_ERR_RUNTIME = 4   /* the shader reported run-time errors (the error callback saw them) */
} sheen_status;

/* What a status means, in a few words ("unknown status" for a value that is
 * none of the above); never NULL, never to be freed. The whole message of a
 * call made without a context (sheen_context_create, sheen_set_plugin_path,
 * sheen_diagnostic_get, sheen_shader_param, sheen_execution_output_info),
 * whose one failure is SHEEN_ERR_ARGUMENT: a NULL pointer, a negative
 * count or an index out of range. */
const char* sheen_status_string(sheen_status status);

typedef enum sheen_severity { SHEEN_NOTE = 0, SHEEN_WARNING = 1, SHEEN_ERROR = 2 } sheen_severity;

typedef struct sheen_context sheen_context;
typedef struct sheen_shader sheen_shader;
typedef struct sheen_instance sheen_instance;
typedef struct sheen_grid sheen_grid;
typedef struct sheen_lights sheen_lights;
typedef struct sheen_execution sheen_execution;
typedef struct sheen_image sheen_image;

int sheen_api_version(void);
const char* sheen_version_string(void);

/* A datum that the host's query callback gives attribute(), option() or
 * rendererinfo(): numbers (every component of every element, in order) or
 * strings. The value is Sheen's; the callback sets it, Sheen copies. */
typedef struct sheen_value sheen_value;
void sheen_value_set_floats(sheen_value* value, const float* floats, int count);
void sheen_value_set_strings(sheen_value* value, const char* const* strings, int count);

/* ---- ray queries (docs/rays.md) ---- */

/* The distance of a ray that hits nothing. */
#define SHEEN_RAY_MISS 1e30f

typedef enum sheen_hitsides { SHEEN_HIT_BOTH = 0, SHEEN_HIT_FRONT = 1, SHEEN_HIT_BACK = 2 } sheen_hitsides;

/* The options a shader passed to the query ("samples", "maxdist", ...). */
typedef struct sheen_ray_options {
    int samples;
    float maxdist;     /* SHEEN_RAY_MISS: unlimited */
    float bias;        /* < 0: the host's own */
    sheen_hitsides hitsides;
    float coneangle;   /* radians; < 0: the query's default (docs/rays.md) */
    const char* label; /* "" when none */
    const char* subset; /* the trace group, "" for every object */
} sheen_ray_options;

/* A host's ray tracer: one call per query and grid with the active points'
 * rays (`count` of them), never one per point. Positions and directions
 * are component planes (x of every ray, then y, then z) in "current"
 * space; directions need not be unit; results are planes too. Every
 * callback may be NULL: that query then answers the default of a host
 * without rays (no hit, black, no occlusion, full transmission). */
typedef struct sheen_rays {
    void* user;
    /* The nearest hit of each ray: its distance along the normalized
     * direction (SHEEN_RAY_MISS on a miss), the position and the normal there
     * (facing the ray's origin). rayhittest, visibility, trace's distance. */
    void (*intersect)(void* user, int count, const float* origins, const float* directions,
                      const sheen_ray_options* options, float* distance, float* P, float* N);
    /* What each ray sees: the hit point's colour as its surface shades it
     * (black on a miss) and the hit distance (SHEEN_RAY_MISS on a miss).
     * trace, and gather's "surface:Ci". */
    void (*trace)(void* user, int count, const float* origins, const float* directions,
                  const sheen_ray_options* options, float* distance, float* rgb);
    /* The cosine-weighted fraction of the cone around N (options->coneangle,
     * the hemisphere by default) occluded within maxdist, per point. */
    void (*occlusion)(void* user, int count, const float* P, const float* N, const sheen_ray_options* options,
                      float* occluded);
    /* The light arriving over the same cone, cosine-weighted, per point. */
    void (*indirectdiffuse)(void* user, int count, const float* P, const float* N,
                            const sheen_ray_options* options, float* rgb);
    /* The light transmitted from each point `from` to from + `span`: 1
     * unoccluded, 0 blocked. */
    void (*transmission)(void* user, int count, const float* from, const float* span,
                         const sheen_ray_options* options, float* rgb);
} sheen_rays;

/* ---- textures (docs/textures.md) ---- */

/* What a texture callback returns. */
#define SHEEN_LOOKUP_OK 1      /* the result planes are filled */
#define SHEEN_LOOKUP_FAILED 0  /* the file cannot be read: the lookups give the fill value, with a warning */
#define SHEEN_LOOKUP_DEFAULT (-1) /* not the host's: Sheen's own (OpenImageIO's TextureSystem) looks it up */

/* The options a shader passed to texture(), environment() or shadow(),
 * resolved for the call. Per-point blur and width are in the points. */
typedef struct sheen_texture_options {
    int first_channel; /* "file"[c] or "channel" */
    float fill;        /* for channels the file lacks */
    int samples;       /* "samples": 0 = the texture system's default */
    const char* filter; /* "filter": "" = the default ("gaussian") */
    const char* swrap;  /* "wrap"/"swrap": "" = what the file says */
    const char* twrap;
    int lerp;   /* "lerp": -1 default, 0 one MIP level, 1 blend two */
    float bias; /* shadow(): the depth bias */
} sheen_texture_options;

/* The points of one lookup (all of one file name): `count` of each, as
 * planes. texture(): s, t and their changes over the point along x (u) and
 * y (v). environment(): the direction p (x, y, z planes) as the shader gives
 * it, and its changes; shadow(): the point p in world space, and its
 * changes. A NULL array is its default for every point: changes 0, blur 0,
 * width 1. */
typedef struct sheen_texture_points {
    int count;
    const float *s, *t, *dsdx, *dtdx, *dsdy, *dtdy;
    const float *p[3], *dpdx[3], *dpdy[3];
    const float *sblur, *tblur, *swidth, *twidth;
} sheen_texture_points;

/* A host's own texture system: one call per lookup and file name over a
 * batch of points, never one per point. A lookup writes `nchannels` planes
 * of count floats to out (channel c at out + c * count; shadow() has one:
 * the fraction in shadow) and returns SHEEN_LOOKUP_OK, _FAILED or _DEFAULT.
 * `info` answers textureinfo(file, name) with sheen_value_set_floats or
 * _strings. Every callback may be NULL, and a NULL sheen_host.textures
 * means all are: that call is then OpenImageIO's TextureSystem's, as is
 * every bake, bake3d and texture3d. */
typedef struct sheen_textures {
    void* user;
    int (*texture)(void* user, const char* file, const sheen_texture_options* options,
                   const sheen_texture_points* points, int nchannels, float* out);
    int (*environment)(void* user, const char* file, const sheen_texture_options* options,
                       const sheen_texture_points* points, int nchannels, float* out);
    int (*shadow)(void* user, const char* file, const sheen_texture_options* options,
                  const sheen_texture_points* points, int nchannels, float* out);
    int (*info)(void* user, const char* file, const char* name, sheen_value* value);
} sheen_textures;

/* What the host gives the shaders. Every callback may be NULL, and then
 * does what Sheen's default host does: print to stdout, errors and warnings
 * to stderr; "current" is camera space and other spaces are identity unless
 * set with sheen_context_set_space; attribute() and option() find nothing,
 * rendererinfo() knows "renderer", "version" and "versionstring"; the
 * clipping planes are 0.1 and 1000; with no `textures`, maps are read
 * through OpenImageIO's TextureSystem (docs/textures.md); with no `rays`,
 * ray queries answer their documented defaults (docs/rays.md). */
typedef struct sheen_host {
    void* user;
    void (*print)(void* user, const char* text);
    void (*error)(void* user, const char* file, int line, const char* message);
    void (*warning)(void* user, const char* file, int line, const char* message);
    /* The matrix from "current" space to `space` (row-major, p' = p * M):
     * return 1 and fill m, or 0 for an unknown space. */
    int (*current_to)(void* user, const char* space, float m[16]);
    /* attribute(), option() and rendererinfo() (kind is the function's name):
     * return 1 after setting *value, or 0 when the host has no such datum
     * (then the default host's answer, if any, is used). A value that does
     * not fit the shader's variable makes the call return 0 in the shader. */
    int (*query)(void* user, const char* kind, const char* name, sheen_value* value);
    /* The camera-space depth of the near and far clipping planes (depth()). */
    void (*clipping)(void* user, float* near_plane, float* far_plane);
    /* The ray tracer, or NULL; the context copies the struct it points to. */
    const sheen_rays* rays;
    /* The host's texture system, or NULL (OpenImageIO's); copied as rays is. */
    const sheen_textures* textures;
} sheen_host;

/* host may be NULL (every default). The context copies the struct. */
sheen_status sheen_context_create(const sheen_host* host, sheen_context** out);
void sheen_context_destroy(sheen_context* ctx);
/* The message of the last failed call on this context ("" if none). */
const char* sheen_context_error(const sheen_context* ctx);
/* A named space for the default current_to (the matrix from current space to it). */
sheen_status sheen_context_set_space(sheen_context* ctx, const char* name, const float current_to_space[16]);
/* What the default current_to answers (for a host's callback to fall back
 * on): the spaces of sheen_context_set_space, "current", "camera", "world",
 * "object" and "shader" the identity unless set, "screen", "NDC" and
 * "raster" of a 90-degree camera onto 640 x 640 pixels. 1 and m filled, or
 * 0 for a space it does not know. */
int sheen_context_default_space(const sheen_context* ctx, const char* space, float m[16]);

/* How the executions and lights made on this context after the call compute
 * the math built-ins: SHEEN_MATH_PRECISE (the default) to the last bit of
 * their definitions, SHEEN_MATH_FAST with the faster approximations
 * docs/numerics.md describes. */
typedef enum sheen_math { SHEEN_MATH_PRECISE = 0, SHEEN_MATH_FAST = 1 } sheen_math;
sheen_status sheen_context_set_math(sheen_context* ctx, sheen_math math);

/* Folders searched for plugin shadeops (docs/plugins.md), by compiling and
 * by loading, before those of SHEEN_PLUGIN_PATH; a process-wide setting, as
 * RIB's Option "searchpath" "procedural" is. count 0 clears it. */
sheen_status sheen_set_plugin_path(const char* const* folders, int count);

/* ---- compiling ---- */

typedef struct sheen_compile_options {
    const char* const* include_paths; /* searched by #include, in order */
    int include_path_count;
    const char* const* defines; /* "NAME" or "NAME=VALUE" */
    int define_count;
    int opt_level; /* 0, 1 or 2 */
} sheen_compile_options;

/* Compiles source text (named `name` in messages) or, with source NULL, the
 * file at `name`. options may be NULL (-O2, nothing else). On
 * SHEEN_ERR_COMPILE, *out is NULL and the diagnostics say why. */
sheen_status sheen_compile(sheen_context* ctx, const char* name, const char* source,
                           const sheen_compile_options* options, sheen_shader** out);
/* The diagnostics of the last sheen_compile on this context, in source order. */
int sheen_diagnostic_count(const sheen_context* ctx);
typedef struct sheen_diagnostic {
    const char* file; /* "" when there is no position */
    int line, column;
    sheen_severity severity;
    const char* message;
} sheen_diagnostic;
sheen_status sheen_diagnostic_get(const sheen_context* ctx, int index, sheen_diagnostic* out);

/* Object files (.slo): on disk, or as text in memory (valid until the shader is destroyed). */
sheen_status sheen_shader_load(sheen_context* ctx, const char* path, sheen_shader** out);
/* The same from an object file's text (what sheen_shader_object_text gives):
 * code that travels as text, to another process or machine. */
sheen_status sheen_shader_load_text(sheen_context* ctx, const char* text, sheen_shader** out);
sheen_status sheen_shader_write(sheen_context* ctx, const sheen_shader* shader, const char* path);
const char* sheen_shader_object_text(sheen_shader* shader);
void sheen_shader_destroy(sheen_shader* shader);

/* ---- what a shader is ---- */

const char* sheen_shader_name(const sheen_shader* shader);
const char* sheen_shader_kind(const sheen_shader* shader); /* "surface", "light", ... */
int sheen_shader_param_count(const sheen_shader* shader);
typedef struct sheen_param_info {
    const char* name;
    const char* type; /* "float", "color", "point", "vector", "normal", "matrix", "string" */
    int arraylen;     /* 0: not an array */
    int varying;
    int output;
} sheen_param_info;
sheen_status sheen_shader_param(const sheen_shader* shader, int index, sheen_param_info* out);
/* What running it can reach, as sltell --json's "needs" (docs/sltell-json.md). */
const char* sheen_shader_needs_json(sheen_shader* shader);
/* Everything sltell --json reports (docs/sltell-json.md): kind, name, every
 * parameter with its type, storage and default, and "needs". */
const char* sheen_shader_info_json(sheen_shader* shader);

/* ---- instances: a shader with parameter values ---- */

sheen_status sheen_instance_create(sheen_context* ctx, sheen_shader* shader, sheen_instance** out);
void sheen_instance_destroy(sheen_instance* inst);
/* One value for every point: count floats (every component of every element). */
sheen_status sheen_instance_set_floats(sheen_context* ctx, sheen_instance* inst, const char* name,
                                       const float* values, int count);
sheen_status sheen_instance_set_strings(sheen_context* ctx, sheen_instance* inst, const char* name,
                                        const char* const* values, int count);
/* A varying parameter's value per point: component planes of npoints. */
sheen_status sheen_instance_set_varying(sheen_context* ctx, sheen_instance* inst, const char* name,
                                        const float* planes, int npoints);
/* Folds the values bound now into the code (call after the last set). */
sheen_status sheen_instance_specialize(sheen_context* ctx, sheen_instance* inst);

/* ---- the points shaded ---- */

/* A grid of nu x nv points (u fastest, derivatives from neighbours), or a flat batch of n points. */
sheen_status sheen_grid_create(sheen_context* ctx, int nu, int nv, sheen_grid** out);
sheen_status sheen_batch_create(sheen_context* ctx, int npoints, sheen_grid** out);
void sheen_grid_destroy(sheen_grid* grid);
/* Binds a global: comps floats for every point (uniform), or planes of comps x npoints (varying). */
sheen_status sheen_grid_set_uniform(sheen_context* ctx, sheen_grid* grid, const char* name, const float* values,
                                    int comps);
sheen_status sheen_grid_set_varying(sheen_context* ctx, sheen_grid* grid, const char* name, const float* planes,
                                    int comps);
/* As sheen_grid_set_varying, without a copy: the grid reads the caller's
 * planes, which must stay alive and unchanged until the grid is destroyed
 * or the global is bound again (a host shading its own arrays in batches). */
sheen_status sheen_grid_bind_varying(sheen_context* ctx, sheen_grid* grid, const char* name, const float* planes,
                                     int comps);
/* Where each run on this grid puts an output (Ci, Oi, a global, an output
 * parameter): the caller's planes, comps x npoints floats (comps as
 * sheen_output_info gives them), which must stay alive while the grid is
 * shaded. A varying output is shaded in place there (no copy) unless the
 * batch is shaded as derivative tiles; then, and for a uniform output (its
 * value at every point), the run copies it there at its end. An output the
 * shader has no variable for holds what the global is bound to, or 0. A
 * string output cannot be bound (sheen_execution_output_strings reads it).
 * sheen_execution_output still reads every output. planes NULL unbinds the
 * output. A run fails with SHEEN_ERR_ARGUMENT if comps is not the output's.
 * The grid reads globals the shader only reads from arrays bound with
 * sheen_grid_bind_varying in place too, unless an output's array overlaps
 * them. */
sheen_status sheen_grid_bind_output(sheen_context* ctx, sheen_grid* grid, const char* name, float* planes, int comps);

/* ---- lights (docs/lights.md) ---- */

sheen_status sheen_lights_create(sheen_context* ctx, sheen_lights** out);
void sheen_lights_destroy(sheen_lights* lights);
/* A light instance (kept alive by the caller) and its shader space: the
 * matrix from current space to it, or NULL for current space. */
sheen_status sheen_lights_add(sheen_context* ctx, sheen_lights* lights, sheen_instance* light,
                              const float current_to_shader[16]);

/* ---- running ---- */

sheen_status sheen_execution_create(sheen_context* ctx, sheen_instance* inst, sheen_execution** out);
void sheen_execution_destroy(sheen_execution* exec);
/* Shades the grid under the lights (NULL: none). SHEEN_ERR_RUNTIME when the
 * shader reported errors; the outputs are there all the same. */
sheen_status sheen_execution_run(sheen_context* ctx, sheen_execution* exec, sheen_grid* grid, sheen_lights* lights);
/* Copies an output (Ci, Oi, a global, an output parameter) into `out`:
 * comps planes of the grid's points (a uniform value repeated). *comps gets
 * the floats per point; out may be NULL to ask only that. A uniform output
 * (sheen_output_info.varying 0) may also be read into an `out` of comps
 * floats: its one value. */
sheen_status sheen_execution_output(sheen_context* ctx, const sheen_execution* exec, const char* name, float* out,
                                    size_t out_floats, int* comps);

/* What the last run produced: the output parameters and the globals the
 * shader writes (Ci, Oi, P, N, ...), in the order the shader declares them. */
typedef struct sheen_output_info {
    const char* name;
    const char* type; /* "float", "color", "point", "vector", "normal", "matrix", "string" */
    int arraylen;     /* 0: not an array */
    int comps;        /* values per point: components x elements (elements for strings) */
    int varying;      /* 0: one value for every point */
} sheen_output_info;
int sheen_execution_output_count(const sheen_execution* exec);
sheen_status sheen_execution_output_info(const sheen_execution* exec, int index, sheen_output_info* out);
/* A string output, as sheen_execution_output gives floats: comps planes of
 * the grid's points, or of one string for a uniform output in an `out` of
 * comps. The strings are Sheen's, valid while the library is loaded. */
sheen_status sheen_execution_output_strings(sheen_context* ctx, const sheen_execution* exec, const char* name,
                                            const char** out, size_t out_strings, int* comps);

/* ---- images ---- */

/* Writes width x height pixels of `channels` interleaved floats per pixel,
 * the top row first, to an image file of the format its extension names
 * (any that OpenImageIO writes: .exr, .tif, .png, ...). */
sheen_status sheen_image_write(sheen_context* ctx, const char* path, int width, int height, int channels,
                               const float* pixels);
/* Reads an image file's first subimage through OpenImageIO as floats, in
 * the same layout; SHEEN_ERR_FILE (and the reason) when it cannot. */
sheen_status sheen_image_read(sheen_context* ctx, const char* path, sheen_image** out);
void sheen_image_size(const sheen_image* image, int* width, int* height, int* channels);
/* width x height x channels floats, the image's own: the caller may change them. */
float* sheen_image_pixels(sheen_image* image);
void sheen_image_destroy(sheen_image* image);

#ifdef __cplusplus
}
#endif

#endif /* SHEEN_SHEEN_H */
