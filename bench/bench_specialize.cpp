// sheen_specialize_bench: what ShaderInstance::specialize() costs, beside
// what it saves. Side by side in one run, for the standard plastic (with
// Ks = 0) and the course notes' expensive (bake pass off, the seed scene's
// values): specializing values whose code is not made yet (the optimizer
// runs), new values that share code already made (Kd is shareable), values
// already seen (a cache hit), and shading one 32x32 and one 64x64 grid with
// the specialized and the unspecialized code. docs/optimizer.md quotes the
// figures.
#include "execute.h"
#include "grid.h"
#include "host.h"
#include "shader.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <string>

#ifndef SHEEN_BENCH_SLO_DIR
#error "SHEEN_BENCH_SLO_DIR must name the directory of the compiled benchmark shaders"
#endif

namespace {

using namespace sheen;

std::shared_ptr<const ShaderMaster> load(const std::string& name) {
    return ShaderMaster::load(std::string(SHEEN_BENCH_SLO_DIR) + "/" + name + ".slo");
}

// The seed scene's frame: Option "user" "string pass" [""]. Quiet: the
// missing texture's warning would come once per grid.
class FrameHost : public DefaultHost {
public:
    FrameHost() { set_option("user:pass", HostValue{{}, {""}}); }
    void warning(const RuntimeError&) override {}
};

DefaultHost& frame_host() {
    static FrameHost host;
    return host;
}

// The values each case binds; `kd` varies to make a new set when asked.
void bind_values(ShaderInstance& inst, const std::string& shader, float kd) {
    inst.set_param("Ks", std::vector<float>{0.f});
    inst.set_param("Kd", std::vector<float>{kd});
    if (shader == "expensive") inst.set_param("Ka", std::vector<float>{1.f});
}

// New code: values whose specialized code the master has not made yet, so
// that the optimizer runs. Each iteration takes a fresh master (made, and
// its unfused code prepared, outside the timing, which is manual: only the
// specialize() call is timed).
void BM_SpecializeNewCode(benchmark::State& state, std::string shader) {
    auto object = load(shader)->object();
    for (auto _ : state) {
        auto master = std::make_shared<const ShaderMaster>(object);
        master->unfused();
        ShaderInstance inst(master);
        bind_values(inst, shader, 0.5f);
        auto begin = std::chrono::steady_clock::now();
        inst.specialize(FrameQueries{&frame_host()});
        auto end = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(&inst.runnable());
        state.SetIterationTime(std::chrono::duration<double>(end - begin).count());
    }
}

// New values: each iteration binds a Kd not seen before. Kd is
// shareable (shareable_params), so these instances share the
// code the first one made: what is timed is finding that out. A master
// keeps every specialization it made, and a few distinct values still get
// their own (0 and 1), so every kValuesPerMaster values the run starts over
// with a fresh master, made and specialized once outside the timing.
constexpr int kValuesPerMaster = 1000;

void BM_SpecializeNewValues(benchmark::State& state, std::string shader) {
    auto object = load(shader)->object();
    std::shared_ptr<const ShaderMaster> master;
    float kd = 0.f;
    int made = kValuesPerMaster;
    for (auto _ : state) {
        if (made++ == kValuesPerMaster) {
            state.PauseTiming();
            master = std::make_shared<const ShaderMaster>(object);
            ShaderInstance first(master);
            bind_values(first, shader, 0.5f);
            first.specialize(FrameQueries{&frame_host()});
            made = 1;
            state.ResumeTiming();
        }
        ShaderInstance inst(master);
        bind_values(inst, shader, kd += 1.25f);
        inst.specialize(FrameQueries{&frame_host()});
        benchmark::DoNotOptimize(&inst.runnable());
    }
}

void BM_SpecializeCached(benchmark::State& state, std::string shader) {
    auto master = load(shader);
    for (auto _ : state) {
        ShaderInstance inst(master);
        bind_values(inst, shader, 0.f);
        inst.specialize(FrameQueries{&frame_host()});
        benchmark::DoNotOptimize(&inst.runnable());
    }
}

void BM_Shade(benchmark::State& state, std::string shader, bool specialized) {
    int n = int(state.range(0));
    auto master = load(shader);
    ShaderInstance inst(master);
    bind_values(inst, shader, 0.f);
    if (specialized) inst.specialize(FrameQueries{&frame_host()});
    Grid grid = Grid::unit_square(n, n);
    DefaultHost& host = frame_host();
    for (auto _ : state) {
        Execution exec(inst, host);
        benchmark::DoNotOptimize(exec.run(grid));
    }
    state.counters["ns_per_point"] =
        benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
    for (const char* shader : {"plastic", "expensive"}) {
        std::string s = shader;
        benchmark::RegisterBenchmark(("specialize_new_code/" + s).c_str(), BM_SpecializeNewCode, s)->UseManualTime();
        benchmark::RegisterBenchmark(("specialize_new_values/" + s).c_str(), BM_SpecializeNewValues, s);
        benchmark::RegisterBenchmark(("specialize_cached/" + s).c_str(), BM_SpecializeCached, s);
        benchmark::RegisterBenchmark(("shade_specialized/" + s).c_str(), BM_Shade, s, true)->Arg(32)->Arg(64);
        benchmark::RegisterBenchmark(("shade_unspecialized/" + s).c_str(), BM_Shade, s, false)->Arg(32)->Arg(64);
    }
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
