// The C API (include/sheen/sheen.h) over the C++ one: each handle wraps its
// C++ object, and every entry point turns the C++ exceptions into a status
// with the message kept on the context.
#include <sheen/sheen.h>
#include <sheen/version.h>

#include "c_value.h"
#include "callback_rays.h"
#include "callback_textures.h"
#include "compile.h"
#include "execute.h"
#include "grid.h"
#include "lights.h"
#include "param_info.h"
#include "plugins.h"
#include "shader.h"
#include "texture_loader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The host of sheen_host's callbacks, DefaultHost's answers where one is NULL.
class CallbackHost : public sheen::DefaultHost {
public:
    explicit CallbackHost(const sheen_host& h) : h_(h) {
        if (h.rays) rays_.emplace(*h.rays);
        if (h.textures) textures_.emplace(*h.textures);
    }
    void print(const std::string& text) override {
        if (h_.print) h_.print(h_.user, text.c_str());
        else DefaultHost::print(text);
    }
    void error(const sheen::RuntimeError& e) override {
        if (h_.error) h_.error(h_.user, e.file.c_str(), e.line, e.message.c_str());
        else DefaultHost::error(e);
    }
    void warning(const sheen::RuntimeError& w) override {
        if (h_.warning) h_.warning(h_.user, w.file.c_str(), w.line, w.message.c_str());
        else DefaultHost::warning(w);
    }
    bool current_to(const std::string& space, std::array<float, 16>& m) override {
        if (h_.current_to) return h_.current_to(h_.user, space.c_str(), m.data()) != 0;
        return DefaultHost::current_to(space, m);
    }
    bool query(const std::string& kind, const std::string& name, sheen::HostValue& value) override;
    void clipping(float& near, float& far) override {
        if (h_.clipping) h_.clipping(h_.user, &near, &far);
        else DefaultHost::clipping(near, far);
    }
    sheen::RayHost* rays() override { return rays_ ? &*rays_ : nullptr; }
    sheen::TextureServices* textures() override { return textures_ ? &*textures_ : DefaultHost::textures(); }

private:
    sheen_host h_;
    std::optional<sheen::CallbackRays> rays_;
    std::optional<sheen::CallbackTextures> textures_;
};

}  // namespace

bool CallbackHost::query(const std::string& kind, const std::string& name, sheen::HostValue& value) {
    if (h_.query) {
        sheen_value v;
        if (h_.query(h_.user, kind.c_str(), name.c_str(), &v)) {
            value = std::move(v.value);
            return true;
        }
    }
    return DefaultHost::query(kind, name, value);
}

struct sheen_context {
    explicit sheen_context(const sheen_host& h) : host(h) {}
    CallbackHost host;
    std::string error;
    std::vector<sheen::Diagnostics::Record> diagnostics;
    sheen::ShadingOptions options;  // of the executions and lights made from now on
};
struct sheen_shader {
    std::shared_ptr<const sheen::ShaderMaster> master;
    std::string object_text, needs, info;  // made when asked for
};
struct sheen_instance {
    sheen::ShaderInstance inst;
};
struct sheen_grid {
    sheen::Grid grid;
};
struct sheen_lights {
    sheen::Lights lights;
};
struct sheen_execution {
    std::unique_ptr<sheen::Execution> exec;
    const sheen::ShaderInstance* inst = nullptr;
    int npoints = 0;  // of the last grid run
};
struct sheen_image {
    sheen::Image image;
};

namespace {

sheen_status fail(sheen_context* ctx, sheen_status status, std::string message) {
    if (ctx) ctx->error = std::move(message);
    return status;
}

// Runs f, turning what it throws into a status and the context's message.
template <class F>
sheen_status guarded(sheen_context* ctx, F&& f) {
    if (!ctx) return SHEEN_ERR_ARGUMENT;
    try {
        ctx->error.clear();
        return f();
    } catch (const sheen::UsageError& e) {
        return fail(ctx, SHEEN_ERR_ARGUMENT, e.what());
    } catch (const sheen::ObjectFormatError& e) {
        return fail(ctx, SHEEN_ERR_FILE, e.what());
    } catch (const std::exception& e) {
        return fail(ctx, SHEEN_ERR_ARGUMENT, e.what());
    }
}

template <class... P>
bool any_null(P*... p) {
    return ((p == nullptr) || ...);
}

}  // namespace

extern "C" {

int sheen_api_version(void) { return SHEEN_API_VERSION; }

const char* sheen_status_string(sheen_status status) {
    switch (status) {
    case SHEEN_OK: return "success";
    case SHEEN_ERR_ARGUMENT: return "bad argument: a NULL handle or pointer, an unknown name, a wrong count or type";
    case SHEEN_ERR_COMPILE: return "the shader did not compile (see the diagnostics)";
    case SHEEN_ERR_FILE: return "a file could not be read or written, or is no object file";
    case SHEEN_ERR_RUNTIME: return "the shader reported run-time errors";
    }
    return "unknown status";
}
const char* sheen_version_string(void) { return SHEEN_VERSION_STRING; }

void sheen_value_set_floats(sheen_value* value, const float* floats, int count) {
    if (!value || count < 0 || (count > 0 && !floats)) return;
    value->value.floats.assign(floats, floats + count);
    value->value.strings.clear();
}
void sheen_value_set_strings(sheen_value* value, const char* const* strings, int count) {
    if (!value || count < 0 || (count > 0 && !strings)) return;
    value->value.floats.clear();
    value->value.strings.clear();
    for (int i = 0; i < count; ++i) value->value.strings.emplace_back(strings[i] ? strings[i] : "");
}

sheen_status sheen_context_create(const sheen_host* host, sheen_context** out) {
    if (!out) return SHEEN_ERR_ARGUMENT;
    *out = new sheen_context(host ? *host : sheen_host{});
    return SHEEN_OK;
}
void sheen_context_destroy(sheen_context* ctx) { delete ctx; }
const char* sheen_context_error(const sheen_context* ctx) { return ctx ? ctx->error.c_str() : "no context"; }

sheen_status sheen_context_set_space(sheen_context* ctx, const char* name, const float m[16]) {
    return guarded(ctx, [&] {
        if (any_null(name, m)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_context_set_space: NULL argument");
        std::array<float, 16> a;
        std::copy(m, m + 16, a.begin());
        ctx->host.set_space(name, a);
        return SHEEN_OK;
    });
}

sheen_status sheen_context_set_math(sheen_context* ctx, sheen_math math) {
    return guarded(ctx, [&] {
        if (math != SHEEN_MATH_PRECISE && math != SHEEN_MATH_FAST)
            return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_context_set_math: no such math mode");
        ctx->options.math = math == SHEEN_MATH_FAST ? sheen::MathMode::Fast : sheen::MathMode::Precise;
        return SHEEN_OK;
    });
}

int sheen_context_default_space(const sheen_context* ctx, const char* space, float m[16]) {
    if (any_null(ctx, space, m)) return 0;
    std::array<float, 16> a;
    // The default host's spaces, whatever the host's own callback says.
    if (!const_cast<sheen_context*>(ctx)->host.DefaultHost::current_to(space, a)) return 0;
    std::copy(a.begin(), a.end(), m);
    return 1;
}

sheen_status sheen_set_plugin_path(const char* const* folders, int count) {
    if (count < 0 || (count > 0 && !folders)) return SHEEN_ERR_ARGUMENT;
    std::vector<std::string> dirs;
    for (int i = 0; i < count; ++i) {
        if (!folders[i]) return SHEEN_ERR_ARGUMENT;
        dirs.emplace_back(folders[i]);
    }
    sheen::set_host_plugin_path(std::move(dirs));
    return SHEEN_OK;
}

sheen_status sheen_compile(sheen_context* ctx, const char* name, const char* source,
                           const sheen_compile_options* options, sheen_shader** out) {
    return guarded(ctx, [&] {
        if (any_null(name, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_compile: NULL name or out");
        *out = nullptr;
        sheen::CompileOptions o;
        if (options) {
            if (options->opt_level < 0 || options->opt_level > 2)
                return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_compile: opt_level must be 0, 1 or 2");
            for (int i = 0; i < options->include_path_count; ++i) o.include_dirs.push_back(options->include_paths[i]);
            for (int i = 0; i < options->define_count; ++i) o.defines.push_back(options->defines[i]);
            o.optimize = sheen::OptimizeOptions::level(options->opt_level);
        }
        sheen::SourceManager sources;
        std::ostringstream text;
        std::optional<sheen::ShaderObject> obj;
        {
            sheen::Diagnostics d(sources, text);
            d.set_sorted(true);
            obj = source ? sheen::compile_text(name, source, o, d) : sheen::compile_file(name, o, d);
            d.flush();
            ctx->diagnostics = d.records();
        }
        if (!obj) return fail(ctx, SHEEN_ERR_COMPILE, text.str());
        *out = new sheen_shader{std::make_shared<const sheen::ShaderMaster>(std::move(*obj)), {}, {}, {}};
        return SHEEN_OK;
    });
}

int sheen_diagnostic_count(const sheen_context* ctx) { return ctx ? int(ctx->diagnostics.size()) : 0; }

sheen_status sheen_diagnostic_get(const sheen_context* ctx, int index, sheen_diagnostic* out) {
    if (!ctx || !out || index < 0 || index >= int(ctx->diagnostics.size())) return SHEEN_ERR_ARGUMENT;
    const sheen::Diagnostics::Record& r = ctx->diagnostics[size_t(index)];
    out->file = r.file.c_str();
    out->line = r.line;
    out->column = r.column;
    out->severity = r.severity == sheen::Severity::Error     ? SHEEN_ERROR
                    : r.severity == sheen::Severity::Warning ? SHEEN_WARNING
                                                             : SHEEN_NOTE;
    out->message = r.message.c_str();
    return SHEEN_OK;
}

sheen_status sheen_shader_load(sheen_context* ctx, const char* path, sheen_shader** out) {
    return guarded(ctx, [&] {
        if (any_null(path, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_shader_load: NULL argument");
        *out = nullptr;
        try {
            *out = new sheen_shader{sheen::ShaderMaster::load(path), {}, {}, {}};
        } catch (const sheen::ObjectFormatError& e) {
            return fail(ctx, SHEEN_ERR_FILE, std::string(path) + ": " + e.what());
        }
        return SHEEN_OK;
    });
}

sheen_status sheen_shader_load_text(sheen_context* ctx, const char* text, sheen_shader** out) {
    return guarded(ctx, [&] {
        if (any_null(text, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_shader_load_text: NULL argument");
        *out = nullptr;
        *out = new sheen_shader{std::make_shared<const sheen::ShaderMaster>(sheen::read_object(text)), {}, {}, {}};
        return SHEEN_OK;
    });
}

sheen_status sheen_shader_write(sheen_context* ctx, const sheen_shader* shader, const char* path) {
    return guarded(ctx, [&] {
        if (any_null(shader, path)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_shader_write: NULL argument");
        std::ofstream f(path, std::ios::binary);
        f << sheen::write_object(shader->master->object());
        if (!f) return fail(ctx, SHEEN_ERR_FILE, std::string("cannot write ") + path);
        return SHEEN_OK;
    });
}

const char* sheen_shader_object_text(sheen_shader* shader) {
    if (!shader) return "";
    if (shader->object_text.empty()) shader->object_text = sheen::write_object(shader->master->object());
    return shader->object_text.c_str();
}

void sheen_shader_destroy(sheen_shader* shader) { delete shader; }

const char* sheen_shader_name(const sheen_shader* shader) { return shader ? shader->master->object().name.c_str() : ""; }
const char* sheen_shader_kind(const sheen_shader* shader) {
    return shader ? sheen::shader_kind_name(shader->master->object().kind) : "";
}

namespace {
const char* type_name(sheen::BaseType base) {
    switch (base) {
    case sheen::BaseType::Float: return "float";
    case sheen::BaseType::String: return "string";
    case sheen::BaseType::Color: return "color";
    case sheen::BaseType::Point: return "point";
    case sheen::BaseType::Vector: return "vector";
    case sheen::BaseType::Normal: return "normal";
    case sheen::BaseType::Matrix: return "matrix";
    default: return "void";
    }
}

std::vector<const sheen::Symbol*> params_of(const sheen_shader* shader) {
    std::vector<const sheen::Symbol*> out;
    for (const sheen::Symbol& s : shader->master->object().symbols)
        if (s.kind == sheen::SymbolKind::Param) out.push_back(&s);
    return out;
}
}  // namespace

int sheen_shader_param_count(const sheen_shader* shader) { return shader ? int(params_of(shader).size()) : 0; }

sheen_status sheen_shader_param(const sheen_shader* shader, int index, sheen_param_info* out) {
    if (!shader || !out) return SHEEN_ERR_ARGUMENT;
    auto params = params_of(shader);
    if (index < 0 || index >= int(params.size())) return SHEEN_ERR_ARGUMENT;
    const sheen::Symbol& s = *params[size_t(index)];
    out->name = s.name.c_str();
    out->type = type_name(s.type.base);
    out->arraylen = s.type.arraylen;
    out->varying = s.storage == sheen::Storage::Varying;
    out->output = s.output;
    return SHEEN_OK;
}

const char* sheen_shader_needs_json(sheen_shader* shader) {
    if (!shader) return "";
    if (shader->needs.empty()) shader->needs = sheen::needs_json(shader->master->object()).dump();
    return shader->needs.c_str();
}

const char* sheen_shader_info_json(sheen_shader* shader) {
    if (!shader) return "";
    if (shader->info.empty()) shader->info = sheen::param_info_json(shader->master->object()).dump();
    return shader->info.c_str();
}

sheen_status sheen_instance_create(sheen_context* ctx, sheen_shader* shader, sheen_instance** out) {
    return guarded(ctx, [&] {
        if (any_null(shader, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_instance_create: NULL argument");
        *out = new sheen_instance{sheen::ShaderInstance(shader->master)};
        return SHEEN_OK;
    });
}
void sheen_instance_destroy(sheen_instance* inst) { delete inst; }

sheen_status sheen_instance_set_floats(sheen_context* ctx, sheen_instance* inst, const char* name,
                                       const float* values, int count) {
    return guarded(ctx, [&] {
        if (any_null(inst, name, values) || count < 0) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_instance_set_floats: bad argument");
        inst->inst.set_param(name, std::vector<float>(values, values + count));
        return SHEEN_OK;
    });
}

sheen_status sheen_instance_set_strings(sheen_context* ctx, sheen_instance* inst, const char* name,
                                        const char* const* values, int count) {
    return guarded(ctx, [&] {
        if (any_null(inst, name, values) || count < 0) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_instance_set_strings: bad argument");
        inst->inst.set_param(name, std::vector<std::string>(values, values + count));
        return SHEEN_OK;
    });
}

sheen_status sheen_instance_set_varying(sheen_context* ctx, sheen_instance* inst, const char* name,
                                        const float* planes, int npoints) {
    return guarded(ctx, [&] {
        if (any_null(inst, name, planes) || npoints < 1) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_instance_set_varying: bad argument");
        int index = inst->inst.master().param(name);
        if (index < 0) return fail(ctx, SHEEN_ERR_ARGUMENT, std::string("no parameter '") + name + "'");
        const sheen::Symbol& s = inst->inst.master().object().symbols[size_t(index)];
        size_t per_point = size_t(s.type.components()) * size_t(std::max(1, s.type.arraylen));
        inst->inst.set_varying_param(name, std::vector<float>(planes, planes + per_point * size_t(npoints)), npoints);
        return SHEEN_OK;
    });
}

sheen_status sheen_instance_specialize(sheen_context* ctx, sheen_instance* inst) {
    return guarded(ctx, [&] {
        if (!inst) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_instance_specialize: NULL instance");
        inst->inst.specialize(sheen::FrameQueries{&ctx->host});
        return SHEEN_OK;
    });
}

sheen_status sheen_grid_create(sheen_context* ctx, int nu, int nv, sheen_grid** out) {
    return guarded(ctx, [&] {
        if (!out) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_grid_create: NULL out");
        *out = new sheen_grid{sheen::Grid::surface(nu, nv)};
        return SHEEN_OK;
    });
}

sheen_status sheen_batch_create(sheen_context* ctx, int npoints, sheen_grid** out) {
    return guarded(ctx, [&] {
        if (!out) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_batch_create: NULL out");
        *out = new sheen_grid{sheen::Grid::batch(npoints)};
        return SHEEN_OK;
    });
}

void sheen_grid_destroy(sheen_grid* grid) { delete grid; }

sheen_status sheen_grid_set_uniform(sheen_context* ctx, sheen_grid* grid, const char* name, const float* values,
                                    int comps) {
    return guarded(ctx, [&] {
        if (any_null(grid, name, values) || comps < 1) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_grid_set_uniform: bad argument");
        grid->grid.set_uniform(name, std::vector<float>(values, values + comps));
        return SHEEN_OK;
    });
}

sheen_status sheen_grid_set_varying(sheen_context* ctx, sheen_grid* grid, const char* name, const float* planes,
                                    int comps) {
    return guarded(ctx, [&] {
        if (any_null(grid, name, planes) || comps < 1) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_grid_set_varying: bad argument");
        size_t n = size_t(comps) * size_t(grid->grid.npoints());
        grid->grid.set_varying(name, std::vector<float>(planes, planes + n));
        return SHEEN_OK;
    });
}

sheen_status sheen_grid_bind_varying(sheen_context* ctx, sheen_grid* grid, const char* name, const float* planes,
                                     int comps) {
    return guarded(ctx, [&] {
        if (any_null(grid, name, planes) || comps < 1) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_grid_bind_varying: bad argument");
        grid->grid.bind_varying(name, planes, size_t(comps) * size_t(grid->grid.npoints()));
        return SHEEN_OK;
    });
}

sheen_status sheen_grid_bind_output(sheen_context* ctx, sheen_grid* grid, const char* name, float* planes, int comps) {
    return guarded(ctx, [&] {
        if (any_null(grid, name) || (planes && comps < 1))
            return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_grid_bind_output: bad argument");
        grid->grid.bind_output(name, planes, planes ? size_t(comps) * size_t(grid->grid.npoints()) : 0);
        return SHEEN_OK;
    });
}

sheen_status sheen_lights_create(sheen_context* ctx, sheen_lights** out) {
    return guarded(ctx, [&] {
        if (!out) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_lights_create: NULL out");
        *out = new sheen_lights{sheen::Lights(ctx->host, ctx->options)};
        return SHEEN_OK;
    });
}
void sheen_lights_destroy(sheen_lights* lights) { delete lights; }

sheen_status sheen_lights_add(sheen_context* ctx, sheen_lights* lights, sheen_instance* light,
                              const float current_to_shader[16]) {
    return guarded(ctx, [&] {
        if (any_null(lights, light)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_lights_add: NULL argument");
        std::array<float, 16> m = sheen::Lights::identity();
        if (current_to_shader) std::copy(current_to_shader, current_to_shader + 16, m.begin());
        lights->lights.add(light->inst, m);
        return SHEEN_OK;
    });
}

sheen_status sheen_execution_create(sheen_context* ctx, sheen_instance* inst, sheen_execution** out) {
    return guarded(ctx, [&] {
        if (any_null(inst, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_execution_create: NULL argument");
        *out = new sheen_execution{std::make_unique<sheen::Execution>(inst->inst, ctx->host, ctx->options), &inst->inst, 0};
        return SHEEN_OK;
    });
}
void sheen_execution_destroy(sheen_execution* exec) { delete exec; }

sheen_status sheen_execution_run(sheen_context* ctx, sheen_execution* exec, sheen_grid* grid, sheen_lights* lights) {
    return guarded(ctx, [&] {
        if (any_null(exec, grid)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_execution_run: NULL argument");
        sheen::ShaderGroup group;
        group.surface = exec->exec.get();
        if (lights) {
            lights->lights.begin_grid();
            group.lights = &lights->lights;
        }
        exec->npoints = grid->grid.npoints();
        if (!exec->exec->run(grid->grid, &group))
            return fail(ctx, SHEEN_ERR_RUNTIME, "the shader reported run-time errors");
        return SHEEN_OK;
    });
}

namespace {

// The run's value of a float output, or an argument error.
const sheen::Arg& float_output(const sheen_execution* exec, const char* name) {
    const sheen::Arg* a = exec->exec->value(name);
    if (!a || a->type.base == sheen::BaseType::String)
        throw sheen::UsageError(std::string("no float output '") + name + "'");
    return *a;
}

// The points an output of `per_point` values fills in an array of `size`:
// every point of the run, or one for a uniform value in an array of one.
size_t output_points(const char* call, const sheen_execution* exec, const sheen::Arg& a, size_t per_point,
                     size_t size) {
    size_t n = size_t(exec->npoints);
    if (size >= per_point * n) return n;
    if (!a.varying && size >= per_point) return 1;
    throw sheen::UsageError(std::string(call) + ": the buffer is too small");
}

// The outputs in the order of the shader's symbols: output parameters and written globals.
std::vector<const sheen::Symbol*> outputs_of(const sheen_execution* exec) {
    std::vector<const sheen::Symbol*> out;
    const sheen::ShaderObject& obj = exec->inst->runnable().object();
    for (const sheen::Symbol& s : obj.symbols) {
        bool written_global = s.kind == sheen::SymbolKind::Global &&
                              std::binary_search(obj.globals_written.begin(), obj.globals_written.end(), s.name);
        if ((written_global || (s.kind == sheen::SymbolKind::Param && s.output)) && exec->exec->value(s.name))
            out.push_back(&s);
    }
    return out;
}

}  // namespace

sheen_status sheen_execution_output(sheen_context* ctx, const sheen_execution* exec, const char* name, float* out,
                                    size_t out_floats, int* comps) {
    return guarded(ctx, [&] {
        if (any_null(exec, name)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_execution_output: NULL argument");
        const sheen::Arg& a = float_output(exec, name);
        size_t per_point = size_t(a.comps) * size_t(a.elements);
        if (comps) *comps = int(per_point);
        if (!out) return SHEEN_OK;
        size_t n = output_points("sheen_execution_output", exec, a, per_point, out_floats);
        // Each plane is n consecutive floats in the run's storage as in `out`.
        for (int e = 0; e < a.elements; ++e)
            for (int c = 0; c < a.comps; ++c) {
                float* to = out + size_t(e * a.comps + c) * n;
                if (a.varying) std::copy(a.plane(c, e), a.plane(c, e) + n, to);
                else std::fill(to, to + n, a.at(c, 0, e));
            }
        return SHEEN_OK;
    });
}

int sheen_execution_output_count(const sheen_execution* exec) {
    return exec ? int(outputs_of(exec).size()) : 0;
}

sheen_status sheen_execution_output_info(const sheen_execution* exec, int index, sheen_output_info* out) {
    if (!exec || !out) return SHEEN_ERR_ARGUMENT;
    std::vector<const sheen::Symbol*> outputs = outputs_of(exec);
    if (index < 0 || index >= int(outputs.size())) return SHEEN_ERR_ARGUMENT;
    const sheen::Symbol& s = *outputs[size_t(index)];
    const sheen::Arg& a = *exec->exec->value(s.name);
    out->name = s.name.c_str();
    out->type = type_name(s.type.base);
    out->arraylen = s.type.arraylen;
    out->comps = (a.type.base == sheen::BaseType::String ? 1 : a.comps) * a.elements;
    out->varying = a.varying;
    return SHEEN_OK;
}

sheen_status sheen_execution_output_strings(sheen_context* ctx, const sheen_execution* exec, const char* name,
                                            const char** out, size_t out_strings, int* comps) {
    return guarded(ctx, [&] {
        if (any_null(exec, name)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_execution_output_strings: NULL argument");
        const sheen::Arg* a = exec->exec->value(name);
        if (!a || a->type.base != sheen::BaseType::String)
            return fail(ctx, SHEEN_ERR_ARGUMENT, std::string("no string output '") + name + "'");
        if (comps) *comps = a->elements;
        if (!out) return SHEEN_OK;
        size_t n = output_points("sheen_execution_output_strings", exec, *a, size_t(a->elements), out_strings);
        for (int e = 0; e < a->elements; ++e)
            for (size_t i = 0; i < n; ++i) out[size_t(e) * n + i] = a->str(int(i), e)->c_str();
        return SHEEN_OK;
    });
}

sheen_status sheen_image_write(sheen_context* ctx, const char* path, int width, int height, int channels,
                               const float* pixels) {
    return guarded(ctx, [&] {
        if (any_null(path, pixels)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_image_write: NULL argument");
        if (width <= 0 || height <= 0 || channels <= 0)
            return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_image_write: the size and channel count must be positive");
        std::string problem;
        if (!sheen::write_image(path, width, height, channels, pixels, problem))
            return fail(ctx, SHEEN_ERR_FILE, problem);
        return SHEEN_OK;
    });
}

sheen_status sheen_image_read(sheen_context* ctx, const char* path, sheen_image** out) {
    return guarded(ctx, [&] {
        if (any_null(path, out)) return fail(ctx, SHEEN_ERR_ARGUMENT, "sheen_image_read: NULL argument");
        *out = nullptr;
        auto image = std::make_unique<sheen_image>();
        std::string problem;
        if (!sheen::read_image(path, image->image, problem))
            return fail(ctx, SHEEN_ERR_FILE, std::string(path) + ": " + problem);
        *out = image.release();
        return SHEEN_OK;
    });
}

void sheen_image_size(const sheen_image* image, int* width, int* height, int* channels) {
    if (width) *width = image ? image->image.width : 0;
    if (height) *height = image ? image->image.height : 0;
    if (channels) *channels = image ? image->image.channels : 0;
}

float* sheen_image_pixels(sheen_image* image) { return image ? image->image.pixels.data() : nullptr; }

void sheen_image_destroy(sheen_image* image) { delete image; }

}  // extern "C"
