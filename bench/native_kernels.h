// Hand-written C++ versions of the benchmark shaders over the same SoA
// planes the interpreter uses, in two styles:
//   fused:  one loop over the points, every value in registers;
//   per-op: one loop per operation, every temporary in its own array, as a
//           grid interpreter runs at best (no dispatch, no masks, no assigns).
// They compute what the shaders compute with the interpreter's operand
// values (same constants, same order of float operations, no FMA
// contraction), so their outputs match the interpreter's. The noise of
// bench_plastic calls Sheen's own noise kernel in both styles, so the
// comparison is about the interpreter, not the noise.
#pragma once

#include <cstddef>
#include <vector>

namespace sheen::bench {

// The inputs a shader reads and the outputs it writes, as component planes
// of n points (what Grid::unit_square binds).
struct NativeIO {
    int n = 0;
    const float *u = nullptr, *v = nullptr;
    const float *P[3] = {}, *N[3] = {}, *I[3] = {}, *Ng[3] = {}, *Os[3] = {}, *Cs[3] = {};
    float *Ci[3] = {}, *Oi[3] = {};
};

// Temporaries of the per-operation versions: `count` arrays of n floats,
// allocated once, outside the timed loop.
class Scratch {
public:
    Scratch(int n, int count);
    float* operator[](int k) { return data_.data() + size_t(k) * size_t(n_); }

private:
    int n_;
    std::vector<float> data_;
};

int arith_scratch_planes();
void arith_fused(const NativeIO& io);
void arith_perop(const NativeIO& io, Scratch& s);

int plastic_scratch_planes();
void plastic_fused(const NativeIO& io);
void plastic_perop(const NativeIO& io, Scratch& s);

int velvet_scratch_planes();
void velvet_fused(const NativeIO& io);
void velvet_perop(const NativeIO& io, Scratch& s);

// Which instruction set the native loops were compiled for.
const char* native_isa();

}  // namespace sheen::bench
