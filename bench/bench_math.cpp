// The speed of each math kernel in both math modes, side by side: the
// "speed" column of docs/numerics/math.md. One kernel call over 4096
// varying points, inputs spread over the function's usual domain.
#include "kernel_testing.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using sheen::MathMode;
using sheen::testing::TestArg;

constexpr int kPoints = 4096;

struct Function {
    const char* name;
    float lo, hi;  // the input range
    int arity;
};

const Function kFunctions[] = {
    {"sin", -10, 10, 1},  {"cos", -10, 10, 1},  {"tan", -1.5f, 1.5f, 1}, {"asin", -1, 1, 1},
    {"acos", -1, 1, 1},   {"atan", -10, 10, 1}, {"exp", -10, 10, 1},     {"log", 0.01f, 100, 1},
    {"sqrt", 0, 100, 1},  {"inversesqrt", 0.01f, 100, 1}, {"pow", 0.01f, 4, 2}, {"atan", -10, 10, 2},
};

void run(benchmark::State& state, const Function& f, MathMode mode) {
    std::vector<float> x(kPoints), y(kPoints);
    for (int i = 0; i < kPoints; ++i) {
        x[size_t(i)] = f.lo + (f.hi - f.lo) * float(i) / kPoints;
        y[size_t(i)] = 0.5f + 2.f * float((i * 7919) % kPoints) / kPoints;
    }
    TestArg a = TestArg::varying_floats(x), b = TestArg::varying_floats(y);
    TestArg r = TestArg::result(sheen::TypeDesc(sheen::BaseType::Float), true, kPoints);
    sheen::testing::TestServices services;
    std::vector<TestArg*> operands = {&r, &a};
    if (f.arity == 2) operands.push_back(&b);
    for (auto _ : state) {
        sheen::testing::run_kernel(f.name, operands, services, kPoints, nullptr, {}, mode);
        benchmark::DoNotOptimize(r.floats.data());
    }
    state.counters["ns_per_point"] =
        benchmark::Counter(double(state.iterations()) * kPoints, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

const int registered = [] {
    for (const Function& f : kFunctions)
        for (MathMode mode : {MathMode::Precise, MathMode::Fast}) {
            std::string name = std::string(f.name) + (f.arity == 2 ? "2" : "") +
                               (mode == MathMode::Fast ? "/fast" : "/precise");
            benchmark::RegisterBenchmark(name.c_str(), [f, mode](benchmark::State& s) { run(s, f, mode); });
        }
    return 0;
}();

}  // namespace

BENCHMARK_MAIN();
