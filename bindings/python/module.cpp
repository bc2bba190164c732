// The Python module's native part, `sheen._sheen`: compiling, loading and
// shading through the public C++ API (include/sheen/sheen.hpp), the one an
// embedding host has, and nothing of Sheen's internals. The Python package
// (sheen/__init__.py) turns numpy arrays into the component planes this
// part takes and gives back, and raises its exceptions; what is here deals
// only in planes.
#include <sheen/sheen.hpp>

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace nb = nanobind;

namespace {

// The context that compiles and loads: it owns no shading state, and every
// shade() makes a context of its own. The GIL keeps it to one thread at a
// time. Never destroyed: shaders made with it live as long as Python does.
sheen::Context& loader() {
    static sheen::Context* ctx = new sheen::Context;
    return *ctx;
}

struct Shader {
    std::shared_ptr<const sheen::ShaderMaster> master;
};

using FloatArray = nb::ndarray<const float, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

// A value for a parameter or a global: strings, or floats as component
// planes of `npoints` points (1 for one value for every point). The floats
// of an input are the caller's numpy array, not a copy (a global is bound
// as a view of it: Grid::bind_varying); an output's are the module's own.
struct Value {
    std::vector<std::string> strings;
    std::vector<float> floats;
    bool varying = false;
    std::optional<FloatArray> array;

    std::span<const float> values() const {
        return array ? std::span<const float>(array->data(), array->size()) : std::span<const float>(floats);
    }
    std::vector<float> copy() const { return {values().begin(), values().end()}; }
};

using Values = std::vector<std::pair<std::string, Value>>;
using Diagnostic = std::tuple<std::string, int, int, std::string, std::string>;  // file, line, column, severity, message

std::vector<Diagnostic> diagnostics(const std::vector<sheen::Diagnostic>& from) {
    std::vector<Diagnostic> out;
    for (const sheen::Diagnostic& d : from) {
        const char* severity = d.severity == SHEEN_ERROR ? "error" : d.severity == SHEEN_WARNING ? "warning" : "note";
        out.emplace_back(d.file, d.line, d.column, severity, d.message);
    }
    return out;
}

// Compiles text (or the file at `source` when is_file); returns the shader,
// or none, with every diagnostic.
std::pair<std::optional<Shader>, std::vector<Diagnostic>> compile(const std::string& source, const std::string& name,
                                                                  bool is_file, const std::vector<std::string>& include,
                                                                  const std::vector<std::string>& defines, int opt) {
    sheen::CompileOptions o{include, defines, opt};
    sheen::Context& ctx = loader();
    try {
        sheen::ShaderMaster m = is_file ? ctx.compile_file(source, o) : ctx.compile(name, source, o);
        return {Shader{std::make_shared<const sheen::ShaderMaster>(std::move(m))}, diagnostics(ctx.diagnostics())};
    } catch (const sheen::CompileError& e) {
        return {std::nullopt, diagnostics(e.diagnostics())};
    }
}

// An object file's shader (from its path, or its text); a file that is not
// one is a ValueError, as a bad argument is.
Shader loaded(const std::string& path_or_text, bool is_text) {
    try {
        sheen::Context& ctx = loader();
        sheen::ShaderMaster m = is_text ? ctx.load_text(path_or_text) : ctx.load(path_or_text);
        return Shader{std::make_shared<const sheen::ShaderMaster>(std::move(m))};
    } catch (const sheen::Error& e) {
        throw nb::value_error(e.what());
    }
}

void bind_params(sheen::Instance& inst, const Values& params, int npoints) {
    for (const auto& [name, v] : params) {
        if (!v.strings.empty()) inst.set(name, v.strings);
        else if (v.varying) inst.set_varying(name, v.values().data(), npoints);
        else inst.set(name, v.copy());
    }
}

// A host that keeps the run-time errors, to raise them, and leaves the rest
// to Sheen's defaults.
class PythonHost : public sheen::Host {
public:
    std::vector<std::string> errors;
    void error(const char* file, int line, const char* message) override {
        errors.push_back(std::string(file) + ":" + std::to_string(line) + ": error: " + message);
    }
};

struct Light {
    Shader shader;
    Values params;
    std::vector<float> space;  // 16 numbers, or empty for current space
};

using Outputs = std::vector<std::pair<std::string, Value>>;

// Every output of the run as (name, strings or planes), in the order of
// `infos`. A varying float output's planes are bound to the grid before the
// run (Grid::bind_output), which shades them in place there; the others are
// read after it (read_other_outputs).
Outputs bind_outputs(const std::vector<sheen::OutputInfo>& infos, sheen::Grid& g, int n) {
    Outputs out;
    for (const sheen::OutputInfo& o : infos) {
        Value v;
        v.varying = o.varying;
        if (o.type != "string" && o.varying) {
            v.floats.resize(size_t(o.comps) * size_t(n));
            g.bind_output(o.name, v.floats.data(), o.comps);  // a moved vector keeps its buffer
        }
        out.emplace_back(o.name, std::move(v));
    }
    return out;
}

void read_other_outputs(const sheen::Execution& exec, const std::vector<sheen::OutputInfo>& infos, Outputs& out) {
    for (size_t i = 0; i < infos.size(); ++i) {
        const sheen::OutputInfo& o = infos[i];
        Value& v = out[i].second;
        if (o.type == "string") {
            v.strings = exec.output_strings(o.name, !o.varying);
        } else if (!o.varying) {
            v.floats.resize(size_t(o.comps));  // one value for every point
            exec.output(o.name, v.floats.data(), v.floats.size());
        }
    }
}

// Shades nu x nv points (a grid when `grid`, else a flat batch of nu points)
// and returns every output as (name, strings or planes) with the errors.
std::pair<Outputs, std::vector<std::string>> shade(
    const Shader& shader, int nu, int nv, bool grid, const Values& params, const std::vector<Light>& lights,
    const Values& globals, bool specialize, const std::string& math) {
    PythonHost host;
    sheen::Context ctx(host);
    ctx.set_math(math == "fast" ? SHEEN_MATH_FAST : SHEEN_MATH_PRECISE);
    int n = nu * nv;
    sheen::Instance inst(ctx, *shader.master);
    bind_params(inst, params, n);
    if (specialize) inst.specialize();
    sheen::Grid g = grid ? sheen::Grid::grid(ctx, nu, nv) : sheen::Grid::batch(ctx, n);
    for (const auto& [name, v] : globals) {
        std::span<const float> f = v.values();
        if (!v.varying) g.set_uniform(name, v.copy());
        else if (n <= 0 || f.size() % size_t(n) != 0)
            throw nb::value_error(("'" + name + "': no whole number of planes of the points").c_str());
        else g.bind_varying(name, f.data(), int(f.size() / size_t(n)));  // alive until the run ends
    }
    sheen::Lights rig(ctx);
    std::vector<std::unique_ptr<sheen::Instance>> light_instances;
    for (const Light& l : lights) {
        if (!l.space.empty() && l.space.size() != 16)
            throw nb::value_error("a light's space is 16 numbers (a row-major matrix)");
        light_instances.push_back(std::make_unique<sheen::Instance>(ctx, *l.shader.master));
        bind_params(*light_instances.back(), l.params, n);
        if (specialize) light_instances.back()->specialize();
        if (l.space.empty()) {
            rig.add(*light_instances.back());
            continue;
        }
        sheen::Matrix space;
        std::copy(l.space.begin(), l.space.end(), space.begin());
        rig.add(*light_instances.back(), space);
    }
    sheen::Execution exec(inst);
    std::vector<sheen::OutputInfo> infos = exec.outputs();
    Outputs out = bind_outputs(infos, g, n);
    exec.run(g, &rig);  // false on run-time errors, which the host has
    read_other_outputs(exec, infos, out);
    return {std::move(out), host.errors};
}

}  // namespace

NB_MODULE(_sheen, m) {
    m.doc() = "Sheen's native part: use the sheen package, not this module.";
    m.attr("version") = sheen::Context::version_string();

    // Floats travel as float32 numpy arrays: an input's is kept, not copied
    // (the interpreter reads a global the code only reads in place, and
    // copies one it writes into its own planes once per run); a varying
    // output is shaded in place in its Value's planes, and the array
    // returned views them (it keeps its Value alive).
    nb::class_<Value>(m, "Value")
        .def_static("of_strings", [](std::vector<std::string> s) { return Value{std::move(s), {}, false, {}}; })
        .def_static("of_floats", [](FloatArray a, bool varying) { return Value{{}, {}, varying, a}; })
        .def_ro("strings", &Value::strings)
        .def_ro("varying", &Value::varying)
        .def(
            "floats",
            [](const Value& v) {
                std::span<const float> f = v.values();  // an output's: the Value's own, so writable
                return nb::ndarray<nb::numpy, float, nb::ndim<1>>(const_cast<float*>(f.data()), {f.size()},
                                                                   nb::handle());
            },
            nb::rv_policy::reference_internal);

    nb::class_<Shader>(m, "Shader")
        .def_prop_ro("name", [](const Shader& s) { return s.master->name(); })
        .def_prop_ro("kind", [](const Shader& s) { return s.master->kind(); })
        .def_prop_ro("info_json", [](const Shader& s) { return s.master->info_json(); })
        .def_prop_ro("object_text", [](const Shader& s) { return s.master->object_text(); })
        .def("write", [](const Shader& s, const std::string& path) { s.master->write(path); });

    nb::class_<Light>(m, "Light")
        .def(nb::init<>())
        .def_rw("shader", &Light::shader)
        .def_rw("params", &Light::params)
        .def_rw("space", &Light::space);

    m.def("compile", &compile, nb::arg("source"), nb::arg("name"), nb::arg("is_file"), nb::arg("include_paths"),
          nb::arg("defines"), nb::arg("opt"));
    m.def("load", [](const std::string& path) { return loaded(path, false); });
    m.def("load_text", [](const std::string& text) { return loaded(text, true); });
    m.def("shade", &shade, nb::arg("shader"), nb::arg("nu"), nb::arg("nv"), nb::arg("grid"), nb::arg("params"),
          nb::arg("lights"), nb::arg("globals"), nb::arg("specialize"), nb::arg("math"));

    // Images through OpenImageIO (the harness compares outputs with them).
    // A failure is a RuntimeError (sheen::Error is a std::runtime_error).
    m.def("read_image", [](const std::string& path) {
        auto* image = new sheen::Image(loader().read_image(path));
        nb::capsule owner(image, [](void* p) noexcept { delete static_cast<sheen::Image*>(p); });
        return nb::ndarray<nb::numpy, float, nb::ndim<3>>(
            image->pixels(), {size_t(image->height()), size_t(image->width()), size_t(image->channels())}, owner);
    });
    using ImageArray = nb::ndarray<const float, nb::ndim<3>, nb::c_contig, nb::device::cpu>;
    m.def("write_image", [](const std::string& path, ImageArray pixels) {
        loader().write_image(path, int(pixels.shape(1)), int(pixels.shape(0)), int(pixels.shape(2)), pixels.data());
    });

    // A bad argument (an unknown parameter, a wrong count) is a ValueError;
    // the other failures of the API stay RuntimeErrors.
    nb::register_exception_translator([](const std::exception_ptr& p, void*) {
        try {
            std::rethrow_exception(p);
        } catch (const sheen::Error& e) {
            PyErr_SetString(e.status() == SHEEN_ERR_ARGUMENT ? PyExc_ValueError : PyExc_RuntimeError, e.what());
        }
    });
}
