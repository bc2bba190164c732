// Fuzzes the front end: the input is compiled as the shader "fuzz.sl"
// (preprocess, lex, parse, check, lower, optimize at -O2). Errors in the
// input are fine; an exception escaping the compiler, a crash or a
// sanitizer report is a bug. A shader that compiles must also survive the
// object-file round trip, and must shade a small grid the same at -O0 as
// at -O2 with its instance specialized, under the same lights (a
// differential check of the optimizer: a difference aborts), with the parameters' defaults and with
// other values, and the same again in strips of one point (a check of
// strip-mining: a difference in any bit aborts).
#include "compile.h"
#include "execute.h"
#include "lights.h"
#include "roundtrip.h"
#include "shader.h"
#include "texture_services.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace sheen;

// The texture system's lookups, without its bakes: a fuzzed shader's
// bake() and bake3d() would write files of any name where the fuzzer runs.
// The base class answers them as a host that writes no bake files.
class LookupsOnly final : public TextureServices {
public:
    explicit LookupsOnly(TextureServices& t) : t_(t) {}
    bool texture(const std::string& f, const TextureOptions& o, const LookupPoints& p, const LookupResult& r,
                 std::string& problem) override {
        return t_.texture(f, o, p, r, problem);
    }
    bool environment(const std::string& f, const TextureOptions& o, const LookupPoints& p, const LookupResult& r,
                     std::string& problem) override {
        return t_.environment(f, o, p, r, problem);
    }
    bool shadow(const std::string& f, const TextureOptions& o, const LookupPoints& p, const LookupResult& r,
                std::string& problem) override {
        return t_.shadow(f, o, p, r, problem);
    }
    bool texture_info(const std::string& f, const std::string& name, TextureInfoValue& value) override {
        return t_.texture_info(f, name, value);
    }
    void set_memory_kb(double kb) override { t_.set_memory_kb(kb); }
    std::string statistics() override { return t_.statistics(); }
    bool texture3d(const std::string& f, const CloudLookup& lookup, const std::vector<CloudChannel>& channels,
                   float* const* out, float* found, std::string& problem) override {
        return t_.texture3d(f, lookup, channels, out, found, problem);
    }

private:
    TextureServices& t_;
};

// Keeps what shaders print, which -O0 and -O2 must print alike (how often
// too: printf follows the declared storage at every level), swallows what
// they report, and writes no files.
class SilentHost : public DefaultHost {
public:
    void print(const std::string& text) override { printed += text; }
    void error(const RuntimeError&) override {}
    void warning(const RuntimeError&) override {}
    TextureServices* textures() override {
        if (!lookups_)
            if (TextureServices* t = DefaultHost::textures()) lookups_.emplace(*t);
        return lookups_ ? &*lookups_ : nullptr;
    }
    std::string printed;

private:
    std::optional<LookupsOnly> lookups_;
};

struct Shaded {
    bool ok = false;  // ran to the end without a run-time error
    std::unique_ptr<Execution> exec;
};

// The lights every fuzzed shader is shaded under, so that illuminance bodies,
// the lighting functions and lightsource() run: a point light of category
// "key" with an output parameter, a spotlight whose cone leaves out some of
// the grid, and an ambient light.
const std::vector<std::unique_ptr<ShaderInstance>>& fuzz_lights() {
    static const auto lights = [] {
        const char* sources[] = {
            R"(light key(float intensity = 2; output varying float shade = 0; string __category = "key,rim") {
                illuminate(point(0.25, 0.5, -1)) { Cl = intensity / (L . L); shade = xcomp(Ps); }
            })",
            R"(light spot(float intensity = 1) { illuminate(point(0, 0, 0), vector(0, 0, 1), 0.5) Cl = intensity; })",
            R"(light amb(color c = color(0.1, 0.2, 0.3)) { Cl = c; })",
        };
        std::vector<std::unique_ptr<ShaderInstance>> out;
        for (const char* text : sources) {
            SourceManager sources_seen;
            std::ostringstream messages;
            Diagnostics diags(sources_seen, messages);
            std::optional<ShaderObject> obj = compile_text("light.sl", text, CompileOptions{}, diags);
            if (!obj) {
                std::fprintf(stderr, "a fuzzing light does not compile:\n%s", messages.str().c_str());
                std::abort();
            }
            out.push_back(std::make_unique<ShaderInstance>(std::make_shared<const ShaderMaster>(std::move(*obj))));
        }
        return out;
    }();
    return lights;
}

// Runs an instance on a 2x2 grid under the fuzzing lights with a small
// budget (fuzzed loops can be endless), in one pass or, where the code
// allows it, in strips of `strip_points` points.
Shaded shade(const ShaderInstance& instance, SilentHost& host, int strip_points = 0) {
    ShadingOptions options;
    options.instruction_budget = 20000;
    options.strip_points = strip_points;
    Shaded s;
    s.exec = std::make_unique<Execution>(instance, host, options);
    Lights lights(host, options);
    for (const auto& l : fuzz_lights()) lights.add(*l);
    ShaderGroup group;
    group.surface = s.exec.get();
    group.lights = &lights;
    try {
        s.ok = s.exec->run(Grid::unit_square(2, 2), &group);
    } catch (const UsageError&) {
        s.ok = false;  // a default in a space the host does not know, say
    }
    return s;
}

bool finite_values(const Arg& a) {
    if (a.type.base == BaseType::String) return true;
    for (int e = 0; e < a.elements; ++e)
        for (int c = 0; c < a.comps; ++c)
            for (int i = 0; i < a.npoints; ++i)
                if (!std::isfinite(a.at(c, i, e))) return false;
    return true;
}

// The optimizer may turn x*0 into +0 for an infinite or NaN x and keeps -0
// as -0 (docs/optimizer.md): compare finite values with ==, and skip
// outputs where either side is not finite.
bool same_values(const Arg& a, const Arg& b) {
    if (!finite_values(a) || !finite_values(b)) return true;
    int n = std::max(a.npoints, b.npoints);
    for (int e = 0; e < a.elements; ++e) {
        if (a.type.base == BaseType::String) {
            for (int i = 0; i < n; ++i)
                if (*a.str(i, e) != *b.str(i, e)) return false;
            continue;
        }
        for (int c = 0; c < a.comps; ++c)
            for (int i = 0; i < n; ++i)
                if (a.at(c, i, e) != b.at(c, i, e)) return false;
    }
    return true;
}

bool same_bits(const Arg& a, const Arg& b) {
    for (int e = 0; e < a.elements; ++e) {
        if (a.type.base == BaseType::String) {
            for (int i = 0; i < a.npoints; ++i)
                if (*a.str(i, e) != *b.str(i, e)) return false;
            continue;
        }
        for (int c = 0; c < a.comps; ++c)
            if (std::memcmp(a.plane(c, e), b.plane(c, e), sizeof(float) * size_t(a.npoints)) != 0) return false;
    }
    return true;
}

// Strips must give what one pass gives, to the bit (vm/execute.h).
void check_strips(const ShaderInstance& instance, const Shaded& one_pass, SilentHost& host) {
    Shaded strips = shade(instance, host, 1);
    if (!strips.ok || strips.exec->stats().strips == 1) return;  // not stripped, or an error (strips differ there)
    for (const Symbol& s : instance.runnable().object().symbols) {
        if (s.kind != SymbolKind::Global && s.kind != SymbolKind::Param) continue;
        const Arg *va = one_pass.exec->value(s.name), *vb = strips.exec->value(s.name);
        if (va && vb && !same_bits(*va, *vb)) {
            std::fprintf(stderr, "strips of one point and one pass give different values of %s\n", s.name.c_str());
            std::abort();
        }
    }
}

// Every uniform numeric input parameter with a constant default (in the
// -O0 object), bound to that default scaled and shifted: values other than
// the defaults, which specialization folds or, for shareable parameters,
// shares code for (optimizer/shareable_params.cpp).
std::vector<std::pair<std::string, std::vector<float>>> shifted_values(const ShaderObject& plain) {
    std::vector<std::pair<std::string, std::vector<float>>> values;
    for (const Symbol& s : plain.symbols) {
        if (s.kind != SymbolKind::Param || s.output || s.storage != Storage::Uniform || s.type.is_string() ||
            s.has_init_code() || !s.space.empty() || s.value.floats.empty())
            continue;
        std::vector<float> v = s.value.floats;
        for (float& f : v) f = f * 1.5f + 0.25f;
        values.emplace_back(s.name, std::move(v));
    }
    return values;
}

// False if the instance does not take the values (a count that does not match, say).
bool bind_values(ShaderInstance& instance, const std::vector<std::pair<std::string, std::vector<float>>>& values) {
    try {
        for (const auto& [name, v] : values) instance.set_param(name, v);
    } catch (const UsageError&) {
        return false;
    }
    return true;
}

// Outputs of the -O0 reference and of the -O2 specialized instance must agree.
void compare_outputs(const ShaderObject& plain, const ShaderInstance& reference, const ShaderInstance& specialized,
                     const char* what) {
    SilentHost host, specialized_host;
    Shaded a = shade(reference, host), b = shade(specialized, specialized_host);
    if (!a.ok || !b.ok) return;  // errors and budget stops may fall at other points
    if (host.printed != specialized_host.printed) {
        std::fprintf(stderr, "-O0 and -O2 (specialized, %s) print differently:\n%s---\n%s", what, host.printed.c_str(),
                     specialized_host.printed.c_str());
        std::abort();
    }
    check_strips(specialized, b, host);
    for (const Symbol& s : plain.symbols) {
        if (s.kind != SymbolKind::Global && !(s.kind == SymbolKind::Param && s.output)) continue;
        const Arg *va = a.exec->value(s.name), *vb = b.exec->value(s.name);
        if (!va || !vb || !(va->type == vb->type)) continue;
        if (!same_values(*va, *vb)) {
            std::fprintf(stderr, "-O0 and -O2 (specialized, %s) give different values of %s\n", what, s.name.c_str());
            std::abort();
        }
    }
}

void check_optimizer(const std::string& text, const ShaderObject& optimized) {
    SourceManager sources;
    std::ostringstream messages;
    Diagnostics diags(sources, messages);
    CompileOptions o0;
    o0.optimize = OptimizeOptions::level(0);
    std::optional<ShaderObject> plain = compile_text("fuzz.sl", text, o0, diags);
    if (!plain) {
        std::fprintf(stderr, "compiles at -O2 but not at -O0\n");
        std::abort();
    }
    auto plain_master = std::make_shared<const ShaderMaster>(*plain);
    auto optimized_master = std::make_shared<const ShaderMaster>(optimized);
    ShaderInstance reference(plain_master), specialized(optimized_master);
    specialized.specialize();
    compare_outputs(*plain, reference, specialized, "defaults");
    // Other values, specialized from the same master: an instance that
    // shares the defaults' code must read its own values.
    ShaderInstance shifted_reference(plain_master), shifted(optimized_master);
    auto values = shifted_values(*plain);
    if (values.empty() || !bind_values(shifted_reference, values) || !bind_values(shifted, values)) return;
    shifted.specialize();
    compare_outputs(*plain, shifted_reference, shifted, "other values");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    SourceManager sources;
    // The diagnostics are not checked, but writing them runs the code that
    // quotes source lines and places carets.
    std::ostringstream messages;
    Diagnostics diags(sources, messages);
    // Default options: no -I, so an #include resolves only against Sheen's own
    // include directory and a missing file must be an ordinary error.
    std::optional<ShaderObject> obj = compile_text("fuzz.sl", text, CompileOptions{}, diags);
    if (!obj) return 0;
    fuzz::check_round_trip(*obj, "the compiled shader");
    check_optimizer(text, *obj);
    return 0;
}
