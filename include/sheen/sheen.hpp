// Sheen's C++ API: the C API (sheen.h) as C++17 classes, header-only.
// docs/cpp-api.md says what and why; in short: every class here is a thin
// owner of one C handle, so a host built against this header depends only
// on libsheen's C ABI (the sheen_* symbols, SHEEN_API_VERSION), never on
// the layout of Sheen's internal C++ classes, and keeps working with any
// libsheen of the same API version. This is OpenEXR's choice for its C++
// API over the Core C library.
//
// - Failures throw: sheen::Error (the status and the message), and
//   sheen::CompileError (with the diagnostics) for a shader that does not
//   compile. A shader's run-time errors are not exceptions: they reach
//   Host::error, and Execution::run returns false.
// - Handles are move-only RAII owners (Context, ShaderMaster, Instance,
//   Grid, Lights, Execution); each object keeps the Context it was made
//   with, which must outlive it. A context is used by one thread at a time.
// - Arrays are component planes, as in the C API: component c of point i
//   of a value with `comps` floats per point is at [c * npoints + i].
#ifndef SHEEN_SHEEN_HPP
#define SHEEN_SHEEN_HPP

#include <sheen/sheen.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sheen {

// A failed call of the C API: its status and the context's message.
class Error : public std::runtime_error {
public:
    Error(sheen_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
    sheen_status status() const noexcept { return status_; }

private:
    sheen_status status_;
};

// One message of the compiler, at a source position ("" and 0 when none).
struct Diagnostic {
    std::string file;
    int line = 0, column = 0;
    sheen_severity severity = SHEEN_NOTE;
    std::string message;
};

// A shader that did not compile: what() is the compiler's text (with the
// source lines and carets), diagnostics() every message in source order.
class CompileError : public Error {
public:
    CompileError(const std::string& message, std::vector<Diagnostic> diagnostics)
        : Error(SHEEN_ERR_COMPILE, message), diagnostics_(std::move(diagnostics)) {}
    const std::vector<Diagnostic>& diagnostics() const noexcept { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

// A 4x4 matrix, row-major, points as row vectors (p' = p * M).
using Matrix = std::array<float, 16>;

namespace detail {

// Owns a C handle: destroyed with `Destroy`, moved but never copied.
template <class T, void (*Destroy)(T*)>
class Handle {
public:
    Handle() = default;
    explicit Handle(T* p) : p_(p) {}
    Handle(Handle&& o) noexcept : p_(std::exchange(o.p_, nullptr)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            Destroy(p_);
            p_ = std::exchange(o.p_, nullptr);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { Destroy(p_); }
    T* get() const noexcept { return p_; }

private:
    T* p_ = nullptr;
};

inline void check(sheen_context* ctx, sheen_status status) {
    if (status != SHEEN_OK) throw Error(status, sheen_context_error(ctx));
}

}  // namespace detail

// ---- the host interface ----------------------------------------------

// The value a Host::query answer gives attribute(), option() or
// rendererinfo(): numbers (every component of every element) or strings.
class Value {
public:
    explicit Value(sheen_value* v) : v_(v) {}
    void set(const std::vector<float>& floats) { sheen_value_set_floats(v_, floats.data(), int(floats.size())); }
    void set(float f) { sheen_value_set_floats(v_, &f, 1); }
    void set(const std::vector<std::string>& strings) {
        std::vector<const char*> p;
        for (const std::string& s : strings) p.push_back(s.c_str());
        sheen_value_set_strings(v_, p.data(), int(p.size()));
    }
    void set(const std::string& s) { set(std::vector<std::string>{s}); }

private:
    sheen_value* v_;
};

// A host's ray tracer (docs/rays.md): one call per query and grid with the
// active points' rays, `count` of them, as component planes in "current"
// space (x of every ray, then y, then z); results are planes too.
// intersect and trace are what a ray tracer is; the other three answer as
// a host without rays until overridden (no occlusion, black, full
// transmission).
class Rays {
public:
    virtual ~Rays() = default;
    // The nearest hit of each ray: its distance along the normalized
    // direction (SHEEN_RAY_MISS on a miss), the position and the normal
    // there (facing the ray's origin). rayhittest, visibility, trace's distance.
    virtual void intersect(int count, const float* origins, const float* directions, const sheen_ray_options& options,
                           float* distance, float* P, float* N) = 0;
    // What each ray sees: the colour its hit shades to (black on a miss)
    // and the hit distance (SHEEN_RAY_MISS on a miss). trace, gather's "surface:Ci".
    virtual void trace(int count, const float* origins, const float* directions, const sheen_ray_options& options,
                       float* distance, float* rgb) = 0;
    // The cosine-weighted fraction of the cone around N occluded within maxdist.
    virtual void occlusion(int count, const float* P, const float* N, const sheen_ray_options& options,
                           float* occluded) {
        (void)P, (void)N, (void)options;
        for (int i = 0; i < count; ++i) occluded[i] = 0.f;
    }
    // The light arriving over that cone, cosine-weighted (3 planes).
    virtual void indirectdiffuse(int count, const float* P, const float* N, const sheen_ray_options& options,
                                 float* rgb) {
        (void)P, (void)N, (void)options;
        for (int i = 0; i < 3 * count; ++i) rgb[i] = 0.f;
    }
    // The light transmitted from each point `from` to from + `span` (3 planes): 1 unoccluded.
    virtual void transmission(int count, const float* from, const float* span, const sheen_ray_options& options,
                              float* rgb) {
        (void)from, (void)span, (void)options;
        for (int i = 0; i < 3 * count; ++i) rgb[i] = 1.f;
    }
};

// What a texture lookup answers (SHEEN_LOOKUP_*).
enum class Lookup : int {
    ok = SHEEN_LOOKUP_OK,            // the result planes are filled
    failed = SHEEN_LOOKUP_FAILED,    // the file cannot be read: the fill value, with a warning
    use_default = SHEEN_LOOKUP_DEFAULT  // not the host's: OpenImageIO's TextureSystem looks it up
};

// A host's own texture system (docs/textures.md): one call per lookup and
// file name over a batch of points (sheen_texture_points: s, t or a
// direction or point, their changes, per-point blur and width), writing
// `nchannels` planes of points.count floats to `out` (shadow: one, the
// fraction in shadow). Each method's default passes the call to
// OpenImageIO's TextureSystem, so a host overrides only the maps it makes
// itself (procedural ones, its own cache) and leaves files to Sheen.
class Textures {
public:
    virtual ~Textures() = default;
    virtual Lookup texture(const char* file, const sheen_texture_options& options,
                           const sheen_texture_points& points, int nchannels, float* out) {
        (void)file, (void)options, (void)points, (void)nchannels, (void)out;
        return Lookup::use_default;
    }
    virtual Lookup environment(const char* file, const sheen_texture_options& options,
                               const sheen_texture_points& points, int nchannels, float* out) {
        (void)file, (void)options, (void)points, (void)nchannels, (void)out;
        return Lookup::use_default;
    }
    virtual Lookup shadow(const char* file, const sheen_texture_options& options, const sheen_texture_points& points,
                          int nchannels, float* out) {
        (void)file, (void)options, (void)points, (void)nchannels, (void)out;
        return Lookup::use_default;
    }
    // textureinfo(file, name): set `value`; failed when the map has no such datum.
    virtual Lookup info(const char* file, const char* name, Value& value) {
        (void)file, (void)name, (void)value;
        return Lookup::use_default;
    }
};

// What a renderer gives the shaders: override what it knows. Each method's
// default is the answer of Sheen's default host, the one a context without
// a host has; a Context made with a Host asks it for everything.
class Host {
public:
    virtual ~Host() = default;
    // printf output of shaders. Default: stdout.
    virtual void print(const char* text) { std::fputs(text, stdout); }
    // A shader's run-time error or warning at its source line. Default:
    // "file:line: error: message" (or "warning") on stderr.
    virtual void error(const char* file, int line, const char* message) {
        std::fprintf(stderr, "%s:%d: error: %s\n", file, line, message);
    }
    virtual void warning(const char* file, int line, const char* message) {
        std::fprintf(stderr, "%s:%d: warning: %s\n", file, line, message);
    }
    // The matrix from "current" space to `space`; false: Sheen's default
    // spaces answer (those given with Context::set_space, "current" and
    // "camera" the identity, "screen", "NDC" and "raster" of a 90-degree
    // camera), and a space they lack is a run-time error.
    virtual bool current_to(const char* space, Matrix& m) {
        (void)space, (void)m;
        return false;
    }
    // attribute(), option() and rendererinfo() (kind is the function's
    // name): set `value` and return true, or return false and the default
    // host answers (rendererinfo "renderer", "version", "versionstring").
    virtual bool query(const char* kind, const char* name, Value& value) {
        (void)kind, (void)name, (void)value;
        return false;
    }
    // The camera-space depths of the clipping planes, for depth(). Default 0.1 and 1000.
    virtual void clipping(float& near_plane, float& far_plane) {
        near_plane = 0.1f;
        far_plane = 1000.f;
    }
    // The ray tracer, or null: ray queries then answer their defaults. Asked
    // once, when a Context is made with this host, as textures() is.
    virtual Rays* rays() { return nullptr; }
    // The host's texture system, or null: OpenImageIO's TextureSystem.
    virtual Textures* textures() { return nullptr; }
};

namespace detail {

// The sheen_host (and sheen_rays) whose callbacks call a Host's methods.
struct HostAdapter {
    Host* host = nullptr;
    Rays* rays = nullptr;
    Textures* textures = nullptr;
    sheen_context* ctx = nullptr;  // for the default spaces
    sheen_host c_host{};
    sheen_rays c_rays{};
    sheen_textures c_textures{};

    static HostAdapter& of(void* user) { return *static_cast<HostAdapter*>(user); }

    explicit HostAdapter(Host& h) : host(&h), rays(h.rays()), textures(h.textures()) {
        c_host.user = this;
        c_host.print = [](void* u, const char* text) { of(u).host->print(text); };
        c_host.error = [](void* u, const char* file, int line, const char* message) {
            of(u).host->error(file, line, message);
        };
        c_host.warning = [](void* u, const char* file, int line, const char* message) {
            of(u).host->warning(file, line, message);
        };
        c_host.current_to = [](void* u, const char* space, float m[16]) -> int {
            Matrix a{};
            if (of(u).host->current_to(space, a)) {
                for (int i = 0; i < 16; ++i) m[i] = a[size_t(i)];
                return 1;
            }
            return sheen_context_default_space(of(u).ctx, space, m);
        };
        c_host.query = [](void* u, const char* kind, const char* name, sheen_value* v) -> int {
            Value value(v);
            return of(u).host->query(kind, name, value) ? 1 : 0;
        };
        c_host.clipping = [](void* u, float* near_plane, float* far_plane) {
            of(u).host->clipping(*near_plane, *far_plane);
        };
        if (textures) adapt_textures();
        if (rays) adapt_rays();
    }

    void adapt_textures() {
        c_textures.user = this;
        c_textures.texture = [](void* u, const char* file, const sheen_texture_options* o,
                                const sheen_texture_points* p, int nchannels, float* out) {
            return int(of(u).textures->texture(file, *o, *p, nchannels, out));
        };
        c_textures.environment = [](void* u, const char* file, const sheen_texture_options* o,
                                    const sheen_texture_points* p, int nchannels, float* out) {
            return int(of(u).textures->environment(file, *o, *p, nchannels, out));
        };
        c_textures.shadow = [](void* u, const char* file, const sheen_texture_options* o,
                               const sheen_texture_points* p, int nchannels, float* out) {
            return int(of(u).textures->shadow(file, *o, *p, nchannels, out));
        };
        c_textures.info = [](void* u, const char* file, const char* name, sheen_value* v) {
            Value value(v);
            return int(of(u).textures->info(file, name, value));
        };
        c_host.textures = &c_textures;
    }

    void adapt_rays() {
        c_rays.user = this;
        c_rays.intersect = [](void* u, int n, const float* o, const float* d, const sheen_ray_options* opt,
                              float* distance, float* P, float* N) { of(u).rays->intersect(n, o, d, *opt, distance, P, N); };
        c_rays.trace = [](void* u, int n, const float* o, const float* d, const sheen_ray_options* opt,
                          float* distance, float* rgb) { of(u).rays->trace(n, o, d, *opt, distance, rgb); };
        c_rays.occlusion = [](void* u, int n, const float* P, const float* N, const sheen_ray_options* opt,
                              float* occluded) { of(u).rays->occlusion(n, P, N, *opt, occluded); };
        c_rays.indirectdiffuse = [](void* u, int n, const float* P, const float* N, const sheen_ray_options* opt,
                                    float* rgb) { of(u).rays->indirectdiffuse(n, P, N, *opt, rgb); };
        c_rays.transmission = [](void* u, int n, const float* from, const float* span, const sheen_ray_options* opt,
                                 float* rgb) { of(u).rays->transmission(n, from, span, *opt, rgb); };
        c_host.rays = &c_rays;
    }
};

}  // namespace detail

// ---- compiling -----------------------------------------------------------

// Folders searched for plugin shadeops (docs/plugins.md), by compiling and
// by loading, before those of SHEEN_PLUGIN_PATH; process-wide, as RIB's
// Option "searchpath" "procedural" is. No folders clears it.
inline void set_plugin_path(const std::vector<std::string>& folders) {
    std::vector<const char*> p;
    for (const std::string& f : folders) p.push_back(f.c_str());
    sheen_status s = sheen_set_plugin_path(p.data(), int(p.size()));
    if (s != SHEEN_OK) throw Error(s, std::string("sheen_set_plugin_path: ") + sheen_status_string(s));
}

struct CompileOptions {
    std::vector<std::string> include_paths;  // searched by #include, in order
    std::vector<std::string> defines;        // "NAME" or "NAME=VALUE"
    int opt_level = 2;                       // 0, 1 or 2
};

// A parameter of a shader, as sltell reports it.
struct ParamInfo {
    std::string name;
    std::string type;  // "float", "color", "point", "vector", "normal", "matrix", "string"
    int arraylen = 0;  // 0: not an array
    bool varying = false;
    bool output = false;
};

class Context;

// An image's pixels (Context::read_image): width x height pixels of
// `channels` interleaved floats, the top row first.
class Image {
public:
    int width() const { return size(0); }
    int height() const { return size(1); }
    int channels() const { return size(2); }
    float* pixels() const { return sheen_image_pixels(h_.get()); }

    sheen_image* get() const noexcept { return h_.get(); }

private:
    friend class Context;
    explicit Image(sheen_image* image) : h_(image) {}
    int size(int which) const {
        int wh[3] = {0, 0, 0};
        sheen_image_size(h_.get(), &wh[0], &wh[1], &wh[2]);
        return wh[which];
    }
    detail::Handle<sheen_image, sheen_image_destroy> h_;
};

// Compiled code (a master): immutable, shared by the instances made of it.
// What sltell reports: kind, name, parameters, needs.
class ShaderMaster {
public:
    std::string name() const { return sheen_shader_name(h_.get()); }
    std::string kind() const { return sheen_shader_kind(h_.get()); }  // "surface", "light", ...
    std::vector<ParamInfo> params() const {
        std::vector<ParamInfo> out;
        int n = sheen_shader_param_count(h_.get());
        for (int i = 0; i < n; ++i) {
            sheen_param_info p{};
            if (sheen_shader_param(h_.get(), i, &p) != SHEEN_OK) continue;
            out.push_back(ParamInfo{p.name, p.type, p.arraylen, p.varying != 0, p.output != 0});
        }
        return out;
    }
    // What running it can reach, as sltell --json's "needs" (docs/sltell-json.md).
    std::string needs_json() const { return sheen_shader_needs_json(h_.get()); }
    // Everything sltell --json reports: kind, name, parameters with their defaults, needs.
    std::string info_json() const { return sheen_shader_info_json(h_.get()); }
    // The object file's text (.slo), and the file itself.
    std::string object_text() const { return sheen_shader_object_text(h_.get()); }
    inline void write(const std::string& path) const;

    sheen_shader* get() const noexcept { return h_.get(); }
    sheen_context* context() const noexcept { return ctx_; }

private:
    friend class Context;
    ShaderMaster(sheen_context* ctx, sheen_shader* s) : ctx_(ctx), h_(s) {}
    sheen_context* ctx_;
    detail::Handle<sheen_shader, sheen_shader_destroy> h_;
};

// A context: the host, the last error and the last compile's diagnostics.
// Made without a host, it answers as Sheen's default host; made with one,
// it asks the host (which must outlive it) through its virtual methods.
class Context {
public:
    Context() {
        sheen_context* c = nullptr;
        if (sheen_context_create(nullptr, &c) != SHEEN_OK) throw Error(SHEEN_ERR_ARGUMENT, "sheen_context_create failed");
        h_ = Handle(c);
    }
    explicit Context(Host& host) : adapter_(new detail::HostAdapter(host)) {
        sheen_context* c = nullptr;
        if (sheen_context_create(&adapter_->c_host, &c) != SHEEN_OK) {
            delete adapter_;
            throw Error(SHEEN_ERR_ARGUMENT, "sheen_context_create failed");
        }
        adapter_->ctx = c;
        h_ = Handle(c);
    }
    Context(Context&& o) noexcept : h_(std::move(o.h_)), adapter_(std::exchange(o.adapter_, nullptr)) {}
    Context& operator=(Context&&) = delete;  // objects made with it point to it
    Context(const Context&) = delete;
    ~Context() {
        h_ = Handle();
        delete adapter_;
    }

    // The version of libsheen (compare with SHEEN_API_VERSION, this header's).
    static int api_version() { return sheen_api_version(); }
    static std::string version_string() { return sheen_version_string(); }

    // Compiles source text, named `name` in messages. Throws CompileError.
    ShaderMaster compile(const std::string& name, const std::string& source, const CompileOptions& options = {}) {
        return compile_c(name.c_str(), source.c_str(), options);
    }
    ShaderMaster compile_file(const std::string& path, const CompileOptions& options = {}) {
        return compile_c(path.c_str(), nullptr, options);
    }
    // The last compile's diagnostics (a successful compile's warnings too).
    std::vector<Diagnostic> diagnostics() const {
        std::vector<Diagnostic> out;
        int n = sheen_diagnostic_count(get());
        for (int i = 0; i < n; ++i) {
            sheen_diagnostic d{};
            if (sheen_diagnostic_get(get(), i, &d) == SHEEN_OK)
                out.push_back(Diagnostic{d.file, d.line, d.column, d.severity, d.message});
        }
        return out;
    }
    // An object file (.slo).
    ShaderMaster load(const std::string& path) {
        sheen_shader* s = nullptr;
        detail::check(get(), sheen_shader_load(get(), path.c_str(), &s));
        return ShaderMaster(get(), s);
    }
    // The same from an object file's text (ShaderMaster::object_text).
    ShaderMaster load_text(const std::string& text) {
        sheen_shader* s = nullptr;
        detail::check(get(), sheen_shader_load_text(get(), text.c_str(), &s));
        return ShaderMaster(get(), s);
    }
    // The math of the Executions and Lights made from now on (SHEEN_MATH_PRECISE by default).
    void set_math(sheen_math math) { detail::check(get(), sheen_context_set_math(get(), math)); }
    // A named space of the default spaces: the matrix from current space to it.
    void set_space(const std::string& name, const Matrix& current_to_space) {
        detail::check(get(), sheen_context_set_space(get(), name.c_str(), current_to_space.data()));
    }
    // What the default spaces answer (for a Host::current_to that builds on
    // them): those of set_space, "current", "camera", "world", "object" and
    // "shader" the identity unless set, "screen", "NDC" and "raster" of a
    // 90-degree camera onto 640 x 640 pixels. False for a space they lack.
    bool default_space(const std::string& space, Matrix& current_to_space) const {
        return sheen_context_default_space(get(), space.c_str(), current_to_space.data()) != 0;
    }
    // width x height pixels of `channels` interleaved floats, top row first,
    // in any format OpenImageIO writes (by the file's extension).
    void write_image(const std::string& path, int width, int height, int channels, const float* pixels) {
        detail::check(get(), sheen_image_write(get(), path.c_str(), width, height, channels, pixels));
    }
    // An image file's first subimage, in the same layout.
    inline Image read_image(const std::string& path);

    sheen_context* get() const noexcept { return h_.get(); }

private:
    using Handle = detail::Handle<sheen_context, sheen_context_destroy>;
    Handle h_;
    detail::HostAdapter* adapter_ = nullptr;  // with a host: the callbacks' user data

    ShaderMaster compile_c(const char* name, const char* source, const CompileOptions& options) {
        std::vector<const char*> includes, defines;
        for (const std::string& s : options.include_paths) includes.push_back(s.c_str());
        for (const std::string& s : options.defines) defines.push_back(s.c_str());
        sheen_compile_options o{includes.data(), int(includes.size()), defines.data(), int(defines.size()),
                                options.opt_level};
        sheen_shader* s = nullptr;
        sheen_status status = sheen_compile(get(), name, source, &o, &s);
        if (status == SHEEN_ERR_COMPILE) throw CompileError(sheen_context_error(get()), diagnostics());
        detail::check(get(), status);
        return ShaderMaster(get(), s);
    }
};

inline Image Context::read_image(const std::string& path) {
    sheen_image* image = nullptr;
    detail::check(get(), sheen_image_read(get(), path.c_str(), &image));
    return Image(image);
}

inline void ShaderMaster::write(const std::string& path) const {
    detail::check(ctx_, sheen_shader_write(ctx_, h_.get(), path.c_str()));
}

// ---- shading ---------------------------------------------------------------

// A shader with parameter values. Setting a parameter after specialize() undoes it.
class Instance {
public:
    explicit Instance(const ShaderMaster& master) : Instance(master.context(), master) {}
    // On another context than the master's (its host, its math): masters are
    // shared by contexts, each of which one thread uses.
    Instance(Context& ctx, const ShaderMaster& master) : Instance(ctx.get(), master) {}
    // One value for every point: every component of every element.
    void set(const std::string& name, const std::vector<float>& values) {
        detail::check(ctx_, sheen_instance_set_floats(ctx_, get(), name.c_str(), values.data(), int(values.size())));
    }
    void set(const std::string& name, float value) { set(name, std::vector<float>{value}); }
    void set(const std::string& name, const std::vector<std::string>& values) {
        std::vector<const char*> p;
        for (const std::string& s : values) p.push_back(s.c_str());
        detail::check(ctx_, sheen_instance_set_strings(ctx_, get(), name.c_str(), p.data(), int(p.size())));
    }
    void set(const std::string& name, const std::string& value) { set(name, std::vector<std::string>{value}); }
    void set(const std::string& name, const char* value) { set(name, std::string(value)); }
    // A varying parameter's value per point: component planes of npoints.
    void set_varying(const std::string& name, const float* planes, int npoints) {
        detail::check(ctx_, sheen_instance_set_varying(ctx_, get(), name.c_str(), planes, npoints));
    }
    // Folds the values bound now into the code (after the last set).
    void specialize() { detail::check(ctx_, sheen_instance_specialize(ctx_, get())); }

    sheen_instance* get() const noexcept { return h_.get(); }
    sheen_context* context() const noexcept { return ctx_; }

private:
    using Handle = detail::Handle<sheen_instance, sheen_instance_destroy>;
    Instance(sheen_context* ctx, const ShaderMaster& master) : ctx_(ctx) {
        sheen_instance* i = nullptr;
        detail::check(ctx_, sheen_instance_create(ctx_, master.get(), &i));
        h_ = Handle(i);
    }
    sheen_context* ctx_;
    Handle h_;
};

// The points shaded: a grid of nu x nv (u fastest, derivatives from
// neighbours) or a flat batch, with the globals the host binds.
class Grid {
public:
    static Grid grid(Context& ctx, int nu, int nv) {
        sheen_grid* g = nullptr;
        detail::check(ctx.get(), sheen_grid_create(ctx.get(), nu, nv, &g));
        return Grid(ctx.get(), g, nu * nv);
    }
    static Grid batch(Context& ctx, int npoints) {
        sheen_grid* g = nullptr;
        detail::check(ctx.get(), sheen_batch_create(ctx.get(), npoints, &g));
        return Grid(ctx.get(), g, npoints);
    }
    int npoints() const noexcept { return npoints_; }
    // A global with one value for every point (comps floats: 1 or 3).
    void set_uniform(const std::string& name, const std::vector<float>& value) {
        detail::check(ctx_, sheen_grid_set_uniform(ctx_, get(), name.c_str(), value.data(), int(value.size())));
    }
    // A global per point: comps planes of npoints() floats.
    void set_varying(const std::string& name, const float* planes, int comps) {
        detail::check(ctx_, sheen_grid_set_varying(ctx_, get(), name.c_str(), planes, comps));
    }
    void set_varying(const std::string& name, const std::vector<float>& planes) {
        set_varying(name, planes.data(), whole_planes("set_varying", name, planes.size()));
    }
    // As set_varying, without a copy: the grid reads the caller's planes
    // (comps of npoints() floats), which must stay alive and unchanged until
    // the grid is destroyed or the global is bound again. A host shading its
    // own arrays in batches binds them once and changes them between runs.
    void bind_varying(const std::string& name, const float* planes, int comps) {
        detail::check(ctx_, sheen_grid_bind_varying(ctx_, get(), name.c_str(), planes, comps));
    }
    void bind_varying(const std::string& name, const std::vector<float>& planes) {
        bind_varying(name, planes.data(), whole_planes("bind_varying", name, planes.size()));
    }
    // A temporary would be gone before the grid reads it.
    void bind_varying(const std::string& name, std::vector<float>&& planes) = delete;
    // Where each run puts an output (Ci, Oi, a global, an output parameter):
    // the caller's planes (comps of npoints() floats), which must stay alive
    // while the grid is shaded; shaded in place where the layout allows,
    // copied at the end of the run otherwise (sheen_grid_bind_output).
    void bind_output(const std::string& name, float* planes, int comps) {
        detail::check(ctx_, sheen_grid_bind_output(ctx_, get(), name.c_str(), planes, comps));
    }
    void bind_output(const std::string& name, std::vector<float>& planes) {
        bind_output(name, planes.data(), whole_planes("bind_output", name, planes.size()));
    }
    void unbind_output(const std::string& name) {
        detail::check(ctx_, sheen_grid_bind_output(ctx_, get(), name.c_str(), nullptr, 0));
    }

    sheen_grid* get() const noexcept { return h_.get(); }

private:
    using Handle = detail::Handle<sheen_grid, sheen_grid_destroy>;
    Grid(sheen_context* ctx, sheen_grid* g, int npoints) : ctx_(ctx), h_(g), npoints_(npoints) {}
    // The planes in `floats` floats, or an Error when they are no whole number.
    int whole_planes(const char* call, const std::string& name, size_t floats) const {
        if (npoints_ <= 0 || floats == 0 || floats % size_t(npoints_) != 0)
            throw Error(SHEEN_ERR_ARGUMENT, std::string("Grid::") + call + "('" + name + "'): " +
                                                std::to_string(floats) + " floats are no whole number of planes of " +
                                                std::to_string(npoints_) + " points");
        return int(floats / size_t(npoints_));
    }
    sheen_context* ctx_;
    Handle h_;
    int npoints_;
};

// The light instances a surface is shaded under (docs/lights.md). The
// instances must outlive it.
class Lights {
public:
    explicit Lights(Context& ctx) : ctx_(ctx.get()) {
        sheen_lights* l = nullptr;
        detail::check(ctx_, sheen_lights_create(ctx_, &l));
        h_ = Handle(l);
    }
    // A light in current space.
    void add(const Instance& light) { detail::check(ctx_, sheen_lights_add(ctx_, get(), light.get(), nullptr)); }
    // A light with its shader space: the matrix from current space to it.
    void add(const Instance& light, const Matrix& current_to_shader) {
        detail::check(ctx_, sheen_lights_add(ctx_, get(), light.get(), current_to_shader.data()));
    }

    sheen_lights* get() const noexcept { return h_.get(); }

private:
    using Handle = detail::Handle<sheen_lights, sheen_lights_destroy>;
    sheen_context* ctx_;
    Handle h_;
};

// One output of a run (sheen_output_info).
struct OutputInfo {
    std::string name;
    std::string type;  // "float", "color", "point", "vector", "normal", "matrix", "string"
    int arraylen = 0;  // 0: not an array
    int comps = 0;     // values per point: components x elements (elements for strings)
    bool varying = false;  // false: one value for every point
};

// Runs an instance on grids and keeps the last run's outputs. One per
// thread: instances and masters may be shared, an Execution may not.
class Execution {
public:
    explicit Execution(const Instance& instance) : ctx_(instance.context()) {
        sheen_execution* e = nullptr;
        detail::check(ctx_, sheen_execution_create(ctx_, instance.get(), &e));
        h_ = Handle(e);
    }
    // Shades the grid (under the lights, when given). False when the shader
    // reported run-time errors (Host::error saw each); the outputs are there
    // all the same. Other failures throw.
    bool run(const Grid& grid, const Lights* lights = nullptr) {
        sheen_status s = sheen_execution_run(ctx_, get(), grid.get(), lights ? lights->get() : nullptr);
        if (s == SHEEN_ERR_RUNTIME) return npoints_ = grid.npoints(), false;
        detail::check(ctx_, s);
        npoints_ = grid.npoints();
        return true;
    }
    // The floats per point of an output (Ci, Oi, a global, an output parameter).
    int comps(const std::string& name) const {
        int comps = 0;
        detail::check(ctx_, sheen_execution_output(ctx_, get(), name.c_str(), nullptr, 0, &comps));
        return comps;
    }
    // An output's planes: comps(name) x the grid's points (a uniform value repeated).
    std::vector<float> output(const std::string& name) const {
        std::vector<float> out(size_t(comps(name)) * size_t(npoints_));
        output(name, out.data(), out.size());
        return out;
    }
    // The same into the caller's array of out_floats (at least comps(name) x
    // the grid's points), a host's own buffer.
    // A uniform output may also be read into comps(name) floats: its one value.
    void output(const std::string& name, float* out, size_t out_floats) const {
        detail::check(ctx_, sheen_execution_output(ctx_, get(), name.c_str(), out, out_floats, nullptr));
    }
    // What the last run produced: the output parameters and the globals the
    // shader writes, in the order the shader declares them.
    std::vector<OutputInfo> outputs() const {
        std::vector<OutputInfo> out;
        int n = sheen_execution_output_count(get());
        for (int i = 0; i < n; ++i) {
            sheen_output_info o{};
            if (sheen_execution_output_info(get(), i, &o) == SHEEN_OK)
                out.push_back(OutputInfo{o.name, o.type, o.arraylen, o.comps, o.varying != 0});
        }
        return out;
    }
    // A string output's planes (its elements x the grid's points), or, when
    // uniform and `one` is set, its elements' one value each.
    std::vector<std::string> output_strings(const std::string& name, bool one = false) const {
        int comps = 0;
        detail::check(ctx_, sheen_execution_output_strings(ctx_, get(), name.c_str(), nullptr, 0, &comps));
        std::vector<const char*> p(size_t(comps) * size_t(one ? 1 : npoints_));
        detail::check(ctx_, sheen_execution_output_strings(ctx_, get(), name.c_str(), p.data(), p.size(), nullptr));
        return std::vector<std::string>(p.begin(), p.end());
    }

    sheen_execution* get() const noexcept { return h_.get(); }

private:
    using Handle = detail::Handle<sheen_execution, sheen_execution_destroy>;
    sheen_context* ctx_;
    Handle h_;
    int npoints_ = 0;
};

}  // namespace sheen

#endif  // SHEEN_SHEEN_HPP
