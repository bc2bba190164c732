// Helpers for unit tests of kernels: operands held in vectors, a services
// object that records errors and printf output, and a one-call runner.
// Only tests and measurement programs (bench/) include this.
#pragma once

#include "kernel.h"
#include "kernel_table.h"

#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sheen::testing {

// An operand with its own storage. Varying values hold npoints values per
// component plane; uniform ones a single value.
struct TestArg {
    TypeDesc type;
    bool varying = false;
    int npoints = 1;
    std::vector<float> floats;
    std::vector<ustring> strings;

    // A uniform value: the components (times the array length).
    static TestArg uniform(TypeDesc t, std::vector<float> v) {
        TestArg a{t, false, 1, std::move(v), {}};
        return a;
    }
    static TestArg uniform_string(std::string_view s) {
        TestArg a{TypeDesc(BaseType::String), false, 1, {}, {intern(s)}};
        return a;
    }
    // A varying value from per-point tuples: points[i] holds the components of point i.
    static TestArg varying_points(TypeDesc t, const std::vector<std::vector<float>>& points) {
        TestArg a{t, true, int(points.size()), {}, {}};
        int comps = t.components() * std::max(1, t.arraylen);
        a.floats.assign(size_t(comps) * points.size(), 0.f);
        for (size_t i = 0; i < points.size(); ++i)
            for (int c = 0; c < comps; ++c) a.floats[size_t(c) * points.size() + i] = points[i].at(size_t(c));
        return a;
    }
    static TestArg varying_floats(const std::vector<float>& values) {
        TestArg a{TypeDesc(BaseType::Float), true, int(values.size()), values, {}};
        return a;
    }
    // Space for a result: zeros (or empty strings).
    static TestArg result(TypeDesc t, bool varying, int npoints) {
        TestArg a{t, varying, varying ? npoints : 1, {}, {}};
        int n = std::max(1, t.arraylen) * (varying ? npoints : 1);
        if (t.base == BaseType::String) a.strings.assign(size_t(n), intern(""));
        else a.floats.assign(size_t(n * t.components()), 0.f);
        return a;
    }

    Arg view() {
        Arg v;
        v.type = type;
        v.varying = varying;
        v.comps = type.components();
        v.elements = std::max(1, type.arraylen);
        v.npoints = varying ? npoints : 1;
        v.f = floats.empty() ? nullptr : floats.data();
        v.s = strings.empty() ? nullptr : strings.data();
        return v;
    }
    // Component c of point i (point 0 when uniform).
    float get(int c, int i = 0, int e = 0) const {
        int n = varying ? npoints : 1;
        return floats.at(size_t((e * type.components() + c) * n + (varying ? i : 0)));
    }
};

class TestServices : public KernelServices {
public:
    std::vector<std::string> errors, warnings, printed;
    std::map<std::string, std::vector<float>> queries;  // "kind:name" -> value
    std::map<std::pair<std::string, std::string>, std::vector<float>> spaces;  // (from, to) -> matrix
    std::map<std::string, Arg> globals;
    float near_plane = 0.1f, far_plane = 1000.f;
    uint32_t seed = 1;

    void error(const KernelContext&, const std::string& message) override { errors.push_back(message); }
    void print(const std::string& text) override { printed.push_back(text); }
    bool space_matrix(ustring from, ustring to, float m[16]) override {
        if (*from == *to || ((*from == "current" || *from == "camera") && (*to == "current" || *to == "camera"))) {
            for (int i = 0; i < 16; ++i) m[i] = i % 5 == 0 ? 1.f : 0.f;
            return true;
        }
        auto it = spaces.find({*from, *to});
        if (it == spaces.end()) return false;
        std::memcpy(m, it->second.data(), 16 * sizeof(float));
        return true;
    }
    void clipping(float& n, float& f) override { n = near_plane, f = far_plane; }
    const Arg* global(std::string_view name) override {
        auto it = globals.find(std::string(name));
        return it == globals.end() ? nullptr : &it->second;
    }
    void warning(const KernelContext&, const std::string& message) override { warnings.push_back(message); }
    bool query(std::string_view kind, ustring name, TypeDesc type, float* floats, ustring*) override {
        auto it = queries.find(std::string(kind) + ":" + *name);
        if (it == queries.end() || it->second.size() != size_t(type.components() * std::max(1, type.arraylen)))
            return false;
        std::copy(it->second.begin(), it->second.end(), floats);
        return true;
    }
    ustring shader_name() override { return intern("test"); }
    float random01() override {
        seed = seed * 1664525u + 1013904223u;
        return float(seed >> 8) * (1.f / 16777216.f);
    }
};

// Runs the standard table's kernel for `op` over these operands (the result
// first), on all points or on those whose mask byte is non-zero. Throws if
// there is no kernel for these operand types.
inline void run_kernel(const std::string& op, std::vector<TestArg*> operands, TestServices& services,
                       int npoints = 1, const std::vector<uint8_t>* mask = nullptr, GridShape grid = {},
                       MathMode math = MathMode::Precise) {
    std::vector<TypeDesc> types;
    std::vector<Arg> args;
    for (TestArg* a : operands) {
        types.push_back(a->type);
        args.push_back(a->view());
    }
    Kernel k = KernelTable::standard().find(op, types);
    if (!k) throw std::runtime_error("no kernel for " + op + " " + operand_code(types.data(), int(types.size())));
    KernelContext ctx;
    ctx.args = args.data();
    ctx.nargs = int(args.size());
    ctx.mask.npoints = npoints;
    ctx.mask.bits = mask ? mask->data() : nullptr;
    ctx.grid = grid;
    ctx.math = math;
    ctx.services = &services;
    k(ctx);
}

}  // namespace sheen::testing
