// Runs a shader instance over a grid: SIMD over the grid's points, one
// kernel call per instruction, varying control flow under run masks.
#pragma once

#include "derivative_tiles.h"
#include "grid.h"
#include "host.h"
#include "shader.h"

#include <cstdint>
#include <deque>
#include <set>
#include <string_view>
#include <vector>

namespace sheen {

struct ShadingOptions {
    MathMode math = MathMode::Precise;
    // Instructions one grid may execute (each counted once however many
    // points it runs for) before the run is stopped as a runaway loop.
    uint64_t instruction_budget = 100'000'000;
    // Report reads of variables that no statement has assigned yet (slower).
    bool check_uninitialized = false;
    // Report the first instruction that produces a NaN or an infinity.
    bool debug_nan = false;
};

struct ExecutionStats {
    uint64_t instructions = 0;        // instructions executed, once per grid each
    uint64_t point_instructions = 0;  // the same weighted by the points they ran for
};

class Execution : private KernelServices {
public:
    Execution(const ShaderInstance& instance, ShadingHost& host, ShadingOptions options = {});

    // Shades the grid. Run-time errors go to the host with their source line;
    // returns false if there were any. The other points' results stay intact.
    // A flat batch with dPdu and dPdv (or other rates) is shaded as derivative
    // tiles when the code takes derivatives (derivative_tiles.h).
    bool run(const Grid& grid);

    // The value of a global or parameter after run() (Ci, Oi, P, N, output
    // parameters, ...), or null when the shader has no such variable.
    const Arg* value(std::string_view name) const;
    // Any symbol's value after run(), by index. Either has a value per point
    // of the host's grid, tiles or not.
    const Arg& symbol(int index) const { return results()[size_t(index)]; }
    const ExecutionStats& stats() const { return stats_; }

private:
    // A run mask: one byte per point, and how many are on.
    struct Level {
        std::vector<uint8_t> bits;
        int count = 0;
    };
    struct LoopFrame {
        size_t running, iteration;  // indices into levels_
        int pc;                     // the loop instruction, for messages
    };

    const ShaderInstance& instance_;
    const ShaderMaster& master_;
    const ShaderObject& object_;
    ShadingHost& host_;
    ShadingOptions options_;
    ExecutionStats stats_;
    DerivativeTiles tiles_;

    int npoints_ = 0;
    GridShape shape_;
    const Grid* grid_ = nullptr;
    std::vector<float> floats_;
    std::vector<std::pair<size_t, size_t>> cleared_ranges_;  // [begin, end) of floats_ reset before each run
    std::vector<ustring> strings_;
    std::vector<Arg> symbols_;        // one view per symbol
    std::vector<Arg> operand_args_;  // one per operand of every instruction
    std::deque<Arg> grid_globals_;   // views of grid bindings the shader does not name (stable addresses)
    std::vector<std::vector<uint8_t>> initialized_;  // check_uninitialized: per symbol and point
    std::vector<Level> levels_;
    std::vector<LoopFrame> loops_;
    std::vector<size_t> calls_;  // the level of each functioncall being run
    const Instruction* current_ = nullptr;
    bool stopped_ = false, nan_reported_ = false;
    int errors_ = 0;
    std::set<std::pair<const Instruction*, std::string>> warned_;    // warnings are given once
    std::set<std::pair<const Instruction*, std::string>> reported_;  // errors, once per run
    uint32_t random_state_ = 0x9e3779b9u;

    // What the host reads after a run: the batch's points when it ran on tiles.
    const std::vector<Arg>& results() const { return tiles_.tiled() ? tiles_.host_symbols() : symbols_; }
    int find_symbol(std::string_view name) const;  // a global or parameter, or -1
    void allocate();
    void bind_inputs();
    void bind_param(int symbol);
    void run_block(int begin, int end);
    void run_kernel(int pc);
    void run_if(int pc);
    void run_loop(int pc);
    void run_light_block(int pc);
    void leave(size_t down_to_level);
    void push_level(const Arg& condition, bool invert);
    void pop_level() { levels_.pop_back(); }
    Level& current() { return levels_.back(); }
    Mask mask_of(const Level& l) const;
    bool uniform_true(const Arg& a) const { return a.f[0] != 0.f; }
    void runtime_error(const Instruction& ins, const std::string& message);
    void check_nan(const Instruction& ins, const Arg* args);
    void check_initialized(const Instruction& ins, int pc);

    // KernelServices
    void error(const KernelContext& ctx, const std::string& message) override;
    void print(const std::string& text) override { host_.print(text); }
    bool space_matrix(ustring from, ustring to, float m[16]) override;
    void clipping(float& near, float& far) override { host_.clipping(near, far); }
    const Arg* global(std::string_view name) override;
    float random01() override;
    void warning(const KernelContext& ctx, const std::string& message) override;
    bool query(std::string_view kind, ustring name, TypeDesc type, float* floats, ustring* strings) override;
    ustring shader_name() override { return intern(object_.name); }
};

}  // namespace sheen
