// Shading in the host's storage. The planes of a varying output that the
// host's grid binds (Grid::bind_output) are the host's array, so that a run
// writes its results where the host wants them; a global the code never
// writes is read from the array the host bound it to (Grid::bind_varying).
// A run then copies neither in nor out. What the layout does not allow is
// copied at the end of the run: a uniform output, one the shader has no
// variable for, and any output of a batch shaded as derivative tiles (whose
// points are not the host's).
#include "execute.h"

#include <fmt/format.h>

#include <algorithm>

namespace sheen {

namespace {

bool overlap(std::span<const float> a, std::span<const float> b) {
    return a.data() < b.data() + b.size() && b.data() < a.data() + a.size();
}

[[noreturn]] void throw_output_size(std::string_view name, size_t per_point, size_t count, size_t npoints) {
    throw UsageError(fmt::format("output '{}' needs {} values per point ({} for {} points), not {}", name, per_point,
                                 per_point * npoints, npoints, count));
}

}  // namespace

// Which grid symbols may be laid in the host's storage, and which outputs
// are copied: worked out again for another host grid, a changed one
// (Grid::stamp), or a change between tiles and none.
// The key is kept only once the plan is whole, so that a grid refused here
// is refused again at its next run.
void Execution::plan_host_storage(const Grid& host_grid) {
    storage_grid_ = nullptr;
    bool tiled = tiles_.tiled();
    if (written_.empty()) {
        written_.assign(object_.symbols.size(), 0);
        for (const Instruction& ins : object_.code)
            for (size_t i = 0; i < ins.args.size(); ++i)
                if (ins.writes(i)) written_[size_t(ins.args[i])] = 1;
        // Light blocks and illuminance set these without naming them.
        for (const char* name : {"L", "Cl", "Ol"})
            if (int s = find_observable(name); s >= 0) written_[size_t(s)] = 1;
    }
    host_planes_.clear();
    copied_outputs_.clear();
    std::vector<uint8_t> has_output(grid_symbols_.size(), 0);
    for (const auto& [name, planes] : host_grid.outputs()) {
        int symbol = find_observable(name);
        if (symbol >= 0 && symbols_[size_t(symbol)].type.is_string())
            throw UsageError(fmt::format("output '{}' is a string: an output array holds floats", name));
        if (symbol >= 0 && in_grid(symbol) && !tiled) {
            size_t slot = size_t(std::lower_bound(grid_symbols_.begin(), grid_symbols_.end(), symbol) -
                                 grid_symbols_.begin());
            host_planes_.push_back({slot, &planes, nullptr});
            has_output[slot] = 1;
        } else {
            copied_outputs_.push_back({symbol, &name, &planes});
        }
    }
    // The tiles' grid is not the host's: its inputs are the tiles' own.
    for (size_t slot = 0; slot < grid_symbols_.size() && !tiled; ++slot) {
        int symbol = grid_symbols_[slot];
        const Symbol& s = object_.symbols[size_t(symbol)];
        if (s.kind != SymbolKind::Global || written_[size_t(symbol)] || has_output[slot]) continue;
        if (const Grid::Binding* b = host_grid.find(s.name); b && b->view()) host_planes_.push_back({slot, nullptr, b});
    }
    storage_grid_ = &host_grid;
    storage_stamp_ = host_grid.stamp();
    storage_tiled_ = tiled;
}

// Points each grid symbol planned for the host's storage at the host's
// array (a view only when it fits whole and no output overlaps it, which
// the run would change under the code's reads). Checked at every run, as a
// binding made again keeps its stamp but may move. Returns whether any
// symbol moved, so that the grid's planes are laid out again.
bool Execution::place_in_host_storage(const Grid& host_grid) {
    std::vector<float*>& want = wanted_places_;  // kept: no allocation per run
    want.assign(grid_symbols_.size(), nullptr);
    size_t n = size_t(host_grid.npoints());
    for (const HostPlanes& h : host_planes_) {
        int symbol = grid_symbols_[h.slot];
        size_t need = symbols_[size_t(symbol)].planes() * n;
        if (h.output) {
            if (h.output->size() != need)
                throw_output_size(object_.symbols[size_t(symbol)].name, need / n, h.output->size(), n);
            want[h.slot] = h.output->data();
            continue;
        }
        std::span<const float> in = h.input->values;
        bool fits = h.input->view() && h.input->varying && in.size() == need;
        for (const auto& entry : host_grid.outputs()) fits = fits && !overlap(in, entry.second);
        // The code never writes this symbol (plan_host_storage), so its planes may be the host's const array.
        if (fits) want[h.slot] = const_cast<float*>(in.data());
    }
    bool moved = want != placed_;
    placed_.swap(want);
    return moved;
}

// The outputs not shaded in place, from the run's results: a varying one's
// planes, a uniform one's value at every point, and for a variable the
// shader does not have, the value the host bound to that global (zero when
// unbound).
void Execution::write_copied_outputs(const Grid& host_grid) const {
    size_t n = size_t(host_grid.npoints());
    for (const CopiedOutput& o : copied_outputs_) {
        float* out = o.planes->data();
        size_t count = o.planes->size();
        if (o.symbol < 0) {
            const Grid::Binding* b = host_grid.find(*o.name);
            if (!b) std::fill_n(out, count, 0.f);
            else if (b->varying && b->values.size() == count) std::copy_n(b->values.data(), count, out);
            else if (!b->varying && b->values.size() * n == count)
                for (size_t p = 0; p < b->values.size(); ++p) std::fill_n(out + p * n, n, b->values[p]);
            else throw_output_size(*o.name, b->values.size() / (b->varying ? n : 1), count, n);
            continue;
        }
        const Arg& a = results()[size_t(o.symbol)];
        size_t planes = a.planes();
        if (count != planes * n) throw_output_size(*o.name, planes, count, n);
        for (size_t p = 0; p < planes; ++p) {
            const float* from = a.f + p * size_t(a.npoints);
            if (a.varying) std::copy_n(from, n, out + p * n);
            else std::fill_n(out + p * n, n, *from);
        }
    }
}

}  // namespace sheen
