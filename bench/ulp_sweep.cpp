// ulp_sweep: the maximum error, in units in the last place, of the math
// kernels in both math modes, against double-precision libm, over a dense
// sweep of each function's domain. Prints the Markdown table that
// docs/numerics/math.md publishes.
//
// Usage: ulp_sweep [samples per function, default 4194304]
//
// Fast mode is measured on every instruction set the CPU has, one column
// each, since the approximations' error differs between them (the hardware
// reciprocal square root estimate has 12 bits on AVX2, 14 on AVX-512).
//
// Half the samples are spaced evenly in value, half evenly in the ordering
// of float bit patterns (so that every binade, down to the denormals where a
// range reaches them, is covered alike). Two-argument functions sweep the
// square grid of two such sets.
#include "kernel_table.h"
#include "kernel_testing.h"

#include <hwy/targets.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using sheen::Arg;
using sheen::BaseType;
using sheen::KernelContext;
using sheen::MathMode;
using sheen::TypeDesc;

// Float bit patterns mapped to integers in the floats' order.
int64_t ordered(float x) {
    int32_t b;
    std::memcpy(&b, &x, 4);
    return b < 0 ? -int64_t(b & 0x7fffffff) : int64_t(b);
}
float from_ordered(int64_t o) {
    int32_t b = o < 0 ? int32_t(-o) | int32_t(0x80000000u) : int32_t(o);
    float x;
    std::memcpy(&x, &b, 4);
    return x;
}

std::vector<float> samples(float lo, float hi, size_t n) {
    std::vector<float> v;
    v.reserve(n);
    const int64_t olo = ordered(lo), ohi = ordered(hi);
    for (size_t i = 0; i < n / 2; ++i) v.push_back(from_ordered(olo + int64_t(double(ohi - olo) * double(i) / double(n / 2 - 1))));
    for (size_t i = 0; v.size() < n; ++i) v.push_back(float(lo + (double(hi) - lo) * double(i) / double(n - n / 2 - 1)));
    return v;
}

// The error of `got` in ULPs of the float nearest to `ref`.
double ulp_error(float got, double ref) {
    if (std::isnan(ref)) return std::isnan(got) ? 0.0 : INFINITY;
    const float r = float(ref);
    if (std::isinf(r)) return got == r ? 0.0 : INFINITY;
    if (got == float(ref) && std::isinf(got)) return 0.0;
    const int e = r == 0.f ? -126 : std::max(std::ilogb(r), -126);
    return std::fabs(double(got) - ref) / std::ldexp(1.0, e - 23);
}


// Runs the kernel for a float function of the inputs over every point.
std::vector<float> run(const std::string& op, std::vector<std::vector<float>>& inputs, MathMode mode) {
    const int n = int(inputs[0].size());
    std::vector<float> out(static_cast<size_t>(n));
    std::vector<Arg> args(inputs.size() + 1);
    std::vector<TypeDesc> types(args.size(), TypeDesc(BaseType::Float));
    for (size_t k = 0; k < args.size(); ++k) {
        args[k].type = types[k];
        args[k].varying = true;
        args[k].comps = 1;
        args[k].npoints = n;
        args[k].f = k == 0 ? out.data() : inputs[k - 1].data();
    }
    sheen::Kernel kernel = sheen::KernelTable::standard().find(op, types);
    if (!kernel) std::abort();
    sheen::testing::TestServices services;
    KernelContext ctx;
    ctx.args = args.data();
    ctx.nargs = int(args.size());
    ctx.mask.npoints = n;
    ctx.math = mode;
    ctx.services = &services;
    kernel(ctx);
    return out;
}

struct Range {
    float lo, hi;
};

struct Sweep {
    const char* name;  // as the table shows it
    const char* op;
    std::vector<Range> ranges;  // one per argument
    std::function<double(double, double)> ref;
};

struct Worst {
    double ulp = 0;
    float x = 0, y = 0;
};

void sweep(const Sweep& s, size_t n) {
    std::vector<std::vector<float>> in;
    if (s.ranges.size() == 1) {
        in.push_back(samples(s.ranges[0].lo, s.ranges[0].hi, n));
    } else {
        const size_t side = size_t(std::sqrt(double(n)));
        const auto xs = samples(s.ranges[0].lo, s.ranges[0].hi, side), ys = samples(s.ranges[1].lo, s.ranges[1].hi, side);
        in.resize(2);
        for (float x : xs)
            for (float y : ys) in[0].push_back(x), in[1].push_back(y);
    }
    // worst[0] for precise mode, then one per fast-mode target.
    const auto targets = hwy::SupportedAndGeneratedTargets();
    std::vector<Worst> worst(targets.size() + 1);
    for (size_t m = 0; m < worst.size(); ++m) {
        if (m > 0) hwy::SetSupportedTargetsForTest(targets[m - 1]);
        const auto got = run(s.op, in, m == 0 ? MathMode::Precise : MathMode::Fast);
        for (size_t i = 0; i < got.size(); ++i) {
            const double x = in[0][i], y = in.size() > 1 ? in[1][i] : 0.0;
            const double e = ulp_error(got[i], s.ref(x, y));
            if (e > worst[m].ulp) worst[m] = {e, float(x), float(y)};
        }
    }
    hwy::SetSupportedTargetsForTest(0);
    auto range = [](const Range& r) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "[%.7g, %.7g]", double(r.lo), double(r.hi));
        return std::string(buf);
    };
    std::string domain = range(s.ranges[0]);
    if (s.ranges.size() > 1) domain += " x " + range(s.ranges[1]);
    std::printf("| %s | %s | %zu |", s.name, domain.c_str(), in[0].size());
    for (const Worst& w : worst) std::printf(" %.2f |", w.ulp);
    // Where the worst fast-mode error is, on the first (best) target.
    if (s.ranges.size() > 1) std::printf(" %.9g, %.9g |\n", double(worst[1].x), double(worst[1].y));
    else std::printf(" %.9g |\n", double(worst[1].x));
}

}  // namespace

int main(int argc, char** argv) {
    const size_t n = argc > 1 ? size_t(std::atoll(argv[1])) : size_t(1) << 22;
    constexpr float kMax = std::numeric_limits<float>::max();
    constexpr float kDenorm = std::numeric_limits<float>::denorm_min();
    const double pi = 3.14159265358979323846;
    const std::vector<Sweep> sweeps = {
        {"sin", "sin", {{-3.1415927f, 3.1415927f}}, [](double x, double) { return std::sin(x); }},
        {"sin", "sin", {{-1e5f, 1e5f}}, [](double x, double) { return std::sin(x); }},
        {"cos", "cos", {{-3.1415927f, 3.1415927f}}, [](double x, double) { return std::cos(x); }},
        {"cos", "cos", {{-1e5f, 1e5f}}, [](double x, double) { return std::cos(x); }},
        {"tan", "tan", {{-1.5f, 1.5f}}, [](double x, double) { return std::tan(x); }},
        {"tan", "tan", {{-1e5f, 1e5f}}, [](double x, double) { return std::tan(x); }},
        {"asin", "asin", {{-1.f, 1.f}}, [](double x, double) { return std::asin(x); }},
        {"acos", "acos", {{-1.f, 1.f}}, [](double x, double) { return std::acos(x); }},
        {"atan", "atan", {{-kMax, kMax}}, [](double x, double) { return std::atan(x); }},
        {"atan(y, x)", "atan", {{-1e4f, 1e4f}, {-1e4f, 1e4f}}, [](double y, double x) { return std::atan2(y, x); }},
        {"exp", "exp", {{-87.3f, 88.7f}}, [](double x, double) { return std::exp(x); }},
        {"exp (to denormals)", "exp", {{-103.f, -87.3f}}, [](double x, double) { return std::exp(x); }},
        {"log", "log", {{kDenorm, kMax}}, [](double x, double) { return std::log(x); }},
        {"log", "log", {{0.5f, 2.f}}, [](double x, double) { return std::log(x); }},
        {"log(x, base)", "log", {{1e-6f, 1e6f}, {1e-3f, 1e3f}},
         [](double x, double b) { return std::log(x) / std::log(b); }},
        {"pow", "pow", {{1e-3f, 1e3f}, {-12.f, 12.f}}, [](double x, double y) { return std::pow(x, y); }},
        {"pow", "pow", {{0.f, 4.f}, {-60.f, 60.f}}, [](double x, double y) { return std::pow(x, y); }},
        {"sqrt", "sqrt", {{0.f, kMax}}, [](double x, double) { return std::sqrt(x); }},
        {"inversesqrt", "inversesqrt", {{kDenorm, kMax}}, [](double x, double) { return 1.0 / std::sqrt(x); }},
        {"radians", "radians", {{-1e6f, 1e6f}}, [pi](double x, double) { return x * (pi / 180); }},
        {"degrees", "degrees", {{-1e6f, 1e6f}}, [pi](double x, double) { return x * (180 / pi); }},
    };
    std::printf("| function | domain | samples | precise |");
    for (int64_t t : hwy::SupportedAndGeneratedTargets()) std::printf(" fast %s |", hwy::TargetName(t));
    std::printf(" fast's worst argument |\n|---|---|---|---|");
    for (size_t i = 0; i <= hwy::SupportedAndGeneratedTargets().size(); ++i) std::printf("---|");
    std::printf("\n");
    for (const Sweep& s : sweeps) sweep(s, n);
}
