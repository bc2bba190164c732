// Derivatives on a flat batch, from the host's rates (docs/derivatives.md,
// "Flat batches"). A flat batch has no neighbours to take differences with.
// When the host says how each point moves along u and v (dPdu and dPdv, or
// Grid::set_rates) and the code takes derivatives, every point is shaded
// with three companions, one step along u (du), one along v (dv) and one
// along both: a 2 x 2 grid per point, the grids stored one after the other
// (GridShape::tiles). The derivative kernels then difference whatever the
// code computed at the four corners, so that any expression has its
// derivative, whatever the optimizer made of the code.
//
// Only the batch's points are the host's. A companion prints nothing (an
// instruction with side effects runs for the host's points alone), reports
// no error of its own (GridShape::host_point), and the host reads back the
// batch's points only (host_symbols()).
#pragma once

#include "grid.h"
#include "kernel.h"
#include "object.h"

#include <cstdint>
#include <vector>

namespace sheen {

class DerivativeTiles {
public:
    // A tile's points: the host's (u, v), then (u+du, v), (u, v+dv) and (u+du, v+dv).
    static constexpr int kTilePoints = 4;

    explicit DerivativeTiles(const ShaderObject& object) : object_(object) {}

    // What a run shades for the host's grid: the grid itself, or its tiles
    // when it is a flat batch with rates and the code takes derivatives
    // (an instruction of a builtin flagged kNeedsDerivatives). The tiles
    // live until the next call. Throws UsageError for rates that do not fit
    // their global's value, or that are given for a global with no value.
    const Grid& grid_to_shade(const Grid& grid);
    // Whether the last grid_to_shade() chose tiles.
    bool tiled() const { return tiled_; }
    // The points shaded for each of the host's: kTilePoints on tiles, else 1.
    int points_per_host_point() const { return tiled_ ? kTilePoints : 1; }

    // On tiles: copies per-point values the host gave (component planes of
    // its points) to the points shaded, each point's value to its companions too.
    void spread(const std::vector<float>& planes, float* out) const;
    // The run mask of instruction pc: on tiles, an instruction with side
    // effects (printf, bake) runs for the host's points only.
    Mask mask(int pc, const Mask& m) { return tiled_ && side_effects_[size_t(pc)] ? host_points(m) : m; }
    // After a run on tiles: every symbol as the host's batch sees it, its
    // varying values at the batch's points only (views valid until the next gather).
    void gather(const std::vector<Arg>& symbols);
    const std::vector<Arg>& host_symbols() const { return host_symbols_; }

private:
    const ShaderObject& object_;
    bool scanned_ = false;      // scan() has run
    bool derivatives_ = false;  // the code takes derivatives
    bool tiled_ = false;
    std::vector<uint8_t> side_effects_;  // per instruction
    Grid grid_;  // the tiles
    std::vector<uint8_t> mask_bits_;
    std::vector<Arg> host_symbols_;
    std::vector<float> host_floats_;
    std::vector<ustring> host_strings_;

    void scan();
    void build_tiles(const Grid& batch);
    Mask host_points(const Mask& m);
};

}  // namespace sheen
