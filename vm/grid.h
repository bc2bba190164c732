// The points one call shades: a REYES grid of nu x nv points (u varying
// fastest), or a flat batch with no neighbours. The host binds the values of
// the predefined variables the shader reads (ShaderObject::globals_read)
// by name: one value for every point (uniform) or one per point. On a flat
// batch, dPdu and dPdv (and set_rates) say how each point moves along u and
// v, which gives it derivatives (vm/derivative_tiles.h).
#pragma once

#include "kernel.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sheen {

class Grid {
public:
    static Grid surface(int nu, int nv);
    static Grid batch(int npoints);
    // A grid of this shape with nothing bound (a light's run on the grid of
    // the shader that asks for light: vm/lights.h).
    static Grid with_shape(const GridShape& shape);
    // A test patch with every predefined variable bound: the unit square
    // u, v in [0,1] at z = 1 in camera ("current") space, seen from the eye
    // at the origin: P = (u, v, 1), I = P, N = Ng = (0, 0, -1) facing the
    // eye, dPdu = (1,0,0), dPdv = (0,1,0), s = u, t = v, du = 1/(nu-1) and
    // dv = 1/(nv-1) (1 along a direction of one point), Cs = Os = 1, Ps = P,
    // E = 0, time = dtime = 0, ncomps = 3, alpha = 1; Ci, Oi, Cl, Ol, L = 0.
    static Grid unit_square(int nu, int nv);
    // The same points and values as a flat batch of nu*nv points, as a ray
    // tracer would hand them over: no neighbours, but rates that say how the
    // point moves (dPdu and dPdv for P; I and Ps move as P does, s as u and
    // t as v), so that derivatives come from derivative tiles.
    static Grid unit_square_batch(int nu, int nv);

    int npoints() const { return shape_.npoints(); }
    const GridShape& shape() const { return shape_; }

    // Binds a global to one value for every point (its components).
    void set_uniform(std::string_view name, std::vector<float> value);
    // Binds a global to one value per point, as component planes (component c
    // of point i at c * npoints + i). Throws UsageError unless the count is a
    // multiple of npoints.
    void set_varying(std::string_view name, std::vector<float> planes);

    // On a flat batch: how a bound global changes along u and v at each
    // point, d/du and d/dv as component planes (as set_varying), so that its
    // derivatives are these rates. P's rates are dPdu and dPdv, u's are
    // (1, 0) and v's (0, 1); any other global without rates keeps its value
    // over the point's footprint (derivative 0). Throws UsageError on a grid
    // with topology (its neighbours give the derivatives), for P, u or v, and
    // unless both are the same whole number of planes of npoints.
    void set_rates(std::string_view name, std::vector<float> d_du, std::vector<float> d_dv);

    // Binds a global to one value per point, as set_varying does, without a
    // copy: the grid reads the caller's `count` floats of planes, which must
    // stay alive and unchanged while the grid is shaded (until the global is
    // bound again or the grid is destroyed). The C API and the Python module
    // bind a host's arrays so.
    void bind_varying(std::string_view name, const float* planes, size_t count);

    // Where a run puts an output (a global or a parameter: Ci, Oi, P, an
    // output parameter, ...): the caller's `count` floats, its component
    // planes for every point (as set_varying lays them out), which must stay
    // alive while the grid is shaded. An Execution shades a varying output
    // in place there when the layout allows (not on derivative tiles) and
    // copies it there at the end of the run otherwise; a uniform one is
    // broadcast to every point, and one the shader has no variable for holds
    // what the global was bound to (zero when unbound). Its value() then
    // views the array. A null `planes` unbinds the output. Throws UsageError
    // unless the count is a multiple of npoints. Runs of two Executions on
    // one grid with outputs bound write the same arrays: one at a time.
    void bind_output(std::string_view name, float* planes, size_t count);
    const std::map<std::string, std::span<float>, std::less<>>& outputs() const { return outputs_; }

    // A global's values: the grid's own copy, or a view of the host's array.
    class Binding {
    public:
        bool varying = false;
        std::span<const float> values;  // of `owned_`, or of the host's array

        Binding() = default;
        Binding(bool is_varying, std::vector<float> owned)
            : varying(is_varying), values(owned), owned_(std::move(owned)) {}
        Binding(bool is_varying, std::span<const float> view) : varying(is_varying), values(view) {}
        // A copy's values are its own copy's when the original owned them.
        Binding(const Binding& b) : varying(b.varying), values(b.values), owned_(b.owned_) { repoint(b); }
        Binding& operator=(const Binding& b) {
            varying = b.varying, values = b.values, owned_ = b.owned_;
            repoint(b);
            return *this;
        }
        // A moved vector keeps its buffer, so `values` stays valid.
        Binding(Binding&&) noexcept = default;
        Binding& operator=(Binding&&) noexcept = default;
        // The values are the host's array (bind_varying), not the grid's copy.
        bool view() const { return !values.empty() && values.data() != owned_.data(); }

    private:
        void repoint(const Binding& b) {
            if (b.values.data() == b.owned_.data()) values = owned_;
        }
        std::vector<float> owned_;
    };
    const Binding* find(std::string_view name) const;

    struct Rates {
        std::vector<float> d_du, d_dv;
    };
    const Rates* find_rates(std::string_view name) const;

    // A number that no other state of any grid has had: a global or an
    // output bound for the first time (or unbound), a rate, a copy and a
    // move (both ends) give new ones; a global or an output bound again
    // keeps its node where it was, and the stamp. What
    // an Execution found in a grid (Binding pointers) holds while the grid at
    // that address has that stamp; it reads the values at every run.
    uint64_t stamp() const { return stamp_.value(); }

private:
    void check_planes(std::string_view name, size_t count) const;
    void bind(std::string_view name, Binding b);

    class Stamp {
    public:
        Stamp() : value_(next()) {}
        Stamp(const Stamp&) : value_(next()) {}
        Stamp(Stamp&& from) noexcept : value_(next()) { from.renew(); }
        Stamp& operator=(const Stamp&) { return renew(), *this; }
        Stamp& operator=(Stamp&& from) noexcept { return renew(), from.renew(), *this; }
        void renew() { value_ = next(); }
        uint64_t value() const { return value_; }

    private:
        static uint64_t next();
        uint64_t value_;
    };

    GridShape shape_;
    Stamp stamp_;
    std::map<std::string, Binding, std::less<>> bindings_;
    std::map<std::string, Rates, std::less<>> rates_;
    std::map<std::string, std::span<float>, std::less<>> outputs_;

    // Builds the tiles of a batch from its bindings and rates (derivative_tiles.h).
    friend class DerivativeTiles;
};

}  // namespace sheen
