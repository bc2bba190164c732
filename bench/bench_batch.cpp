// sheen_batch_bench: the course notes' velvet on a flat batch of points
// under one distant light, every step a C++ host takes per batch: an
// instance specialized for it, the globals bound in a Grid, the lights
// bound, the run, Ci read: copied in and out (BM_VelvetBatch) or bound in
// place (BM_VelvetBatchInPlace). bench/python_overhead.py times the same
// batch through the Python module beside the in-place one and reports the ratio
// (docs/benchmarks.md, "Python overhead"). --points=N sets the batch size
// (default 1,000,000).
#include "execute.h"
#include "grid.h"
#include "host.h"
#include "lights.h"
#include "shader.h"

#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#ifndef SHEEN_BENCH_SLO_DIR
#error "SHEEN_BENCH_SLO_DIR must name the directory of the compiled benchmark shaders"
#endif

namespace {

using namespace sheen;

int g_points = 1'000'000;

std::shared_ptr<const ShaderMaster> load(const std::string& name) {
    return ShaderMaster::load(std::string(SHEEN_BENCH_SLO_DIR) + "/" + name + ".slo");
}

// What python_overhead.py passes: sheen.grids.plane's P, N, I as planes of a
// sqrt(n) x sqrt(n) patch at z = 1 (the points' order does not matter to velvet).
struct Inputs {
    std::vector<float> P, N, I;
    explicit Inputs(int n) : P(3 * size_t(n)), N(3 * size_t(n), 0.f), I(3 * size_t(n)) {
        int side = int(std::ceil(std::sqrt(double(n))));
        for (int i = 0; i < n; ++i) {
            float x = float(i % side) / float(side), y = float(i / side) / float(side);
            P[size_t(i)] = I[size_t(i)] = x;
            P[size_t(n + i)] = I[size_t(n + i)] = y;
            P[size_t(2 * n + i)] = I[size_t(2 * n + i)] = 1.f;
            N[size_t(2 * n + i)] = -1.f;
        }
    }
};

// Every step a host takes per batch. With `in_place` the host's arrays are
// bound in place, as the Python module does: the globals viewed
// (Grid::bind_varying) and Ci shaded in the host's planes
// (Grid::bind_output), no copy in or out. Without, the globals are copied
// into the grid and Ci out of the run.
void shade_batches(benchmark::State& state, bool in_place) {
    auto velvet = load("velvet"), distant = load("distantlight");
    int n = g_points;
    Inputs in(n);
    DefaultHost host;
    std::vector<float> ci(3 * size_t(n));
    for (auto _ : state) {
        ShaderInstance surface(velvet);
        surface.specialize();
        ShaderInstance light(distant);
        light.set_param("to", std::vector<float>{0.3f, 0.2f, 1.f});
        light.specialize();
        Grid grid = Grid::batch(n);
        for (auto [name, planes] : {std::pair{"P", &in.P}, {"N", &in.N}, {"Ng", &in.N}, {"I", &in.I}}) {
            if (in_place) grid.bind_varying(name, planes->data(), planes->size());
            else grid.set_varying(name, *planes);
        }
        if (in_place) grid.bind_output("Ci", ci.data(), ci.size());
        for (const char* c : {"Cs", "Os"}) grid.set_uniform(c, {1.f, 1.f, 1.f});
        Lights lights(host);
        lights.add(light);
        Execution exec(surface, host);
        ShaderGroup group;
        group.surface = &exec;
        group.lights = &lights;
        exec.run(grid, &group);
        if (!in_place) {
            const Arg* a = exec.value("Ci");
            for (int c = 0; c < 3; ++c)
                for (int i = 0; i < n; ++i) ci[size_t(c) * size_t(n) + size_t(i)] = a->at(c, i);
        }
        benchmark::DoNotOptimize(ci.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * n);
}

void BM_VelvetBatch(benchmark::State& state) { shade_batches(state, false); }
void BM_VelvetBatchInPlace(benchmark::State& state) { shade_batches(state, true); }
BENCHMARK(BM_VelvetBatch)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_VelvetBatchInPlace)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
    // --points is ours; the rest goes to Google Benchmark.
    CLI::App app{"sheen_batch_bench"};
    app.add_option("--points", g_points, "points in the batch")->check(CLI::PositiveNumber);
    app.allow_extras();
    CLI11_PARSE(app, argc, argv);
    std::vector<std::string> rest = app.remaining();
    std::vector<char*> args = {argv[0]};
    for (std::string& a : rest) args.push_back(a.data());
    int count = int(args.size());
    benchmark::Initialize(&count, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
