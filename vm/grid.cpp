#include "grid.h"

#include "shader.h"

#include <fmt/format.h>

#include <atomic>

namespace sheen {

namespace {
std::vector<float> copy_of(std::span<const float> values) { return {values.begin(), values.end()}; }
}  // namespace

uint64_t Grid::Stamp::next() {
    static std::atomic<uint64_t> counter{0};
    return ++counter;
}

Grid Grid::surface(int nu, int nv) {
    if (nu < 1 || nv < 1) throw UsageError(fmt::format("a grid needs at least 1 x 1 points, not {} x {}", nu, nv));
    Grid g;
    g.shape_ = GridShape{nu, nv, true};
    return g;
}

Grid Grid::batch(int npoints) {
    if (npoints < 1) throw UsageError(fmt::format("a batch needs at least one point, not {}", npoints));
    Grid g;
    g.shape_ = GridShape{npoints, 1, false};
    return g;
}

Grid Grid::with_shape(const GridShape& shape) {
    if (shape.npoints() < 1) throw UsageError("a grid needs at least one point");
    Grid g;
    g.shape_ = shape;
    return g;
}

Grid Grid::unit_square(int nu, int nv) {
    Grid g = surface(nu, nv);
    size_t n = size_t(g.npoints());
    std::vector<float> u(n), v(n), P(3 * n), N(3 * n), dPdu(3 * n, 0.f), dPdv(3 * n, 0.f);
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            size_t k = size_t(j) * size_t(nu) + size_t(i);
            u[k] = nu > 1 ? float(i) / float(nu - 1) : 0.f;
            v[k] = nv > 1 ? float(j) / float(nv - 1) : 0.f;
            P[k] = u[k], P[n + k] = v[k], P[2 * n + k] = 1.f;
            N[k] = 0.f, N[n + k] = 0.f, N[2 * n + k] = -1.f;
            dPdu[k] = 1.f, dPdv[n + k] = 1.f;
        }
    g.set_varying("u", u);
    g.set_varying("v", v);
    g.set_varying("s", u);
    g.set_varying("t", v);
    g.set_uniform("du", {nu > 1 ? 1.f / float(nu - 1) : 1.f});
    g.set_uniform("dv", {nv > 1 ? 1.f / float(nv - 1) : 1.f});
    g.set_varying("P", P);
    g.set_varying("Ps", P);
    g.set_varying("I", P);
    g.set_varying("N", N);
    g.set_varying("Ng", N);
    g.set_varying("dPdu", dPdu);
    g.set_varying("dPdv", dPdv);
    for (const char* c : {"Cs", "Os"}) g.set_uniform(c, {1.f, 1.f, 1.f});
    g.set_uniform("E", {0.f, 0.f, 0.f});
    g.set_uniform("dPdtime", {0.f, 0.f, 0.f});
    for (const char* f : {"time", "dtime"}) g.set_uniform(f, {0.f});
    g.set_uniform("ncomps", {3.f});
    g.set_uniform("alpha", {1.f});
    return g;
}

Grid Grid::unit_square_batch(int nu, int nv) {
    Grid g = unit_square(nu, nv);
    g.shape_ = batch(g.npoints()).shape_;
    size_t n = size_t(g.npoints());
    std::vector<float> one(n, 1.f), zero(n, 0.f);
    g.set_rates("s", one, zero);
    g.set_rates("t", zero, one);
    for (const char* moves_as_P : {"I", "Ps"}) g.set_rates(moves_as_P, copy_of(g.find("dPdu")->values), copy_of(g.find("dPdv")->values));
    return g;
}

void Grid::set_uniform(std::string_view name, std::vector<float> value) {
    if (value.empty()) throw UsageError(fmt::format("'{}': no value given", name));
    bind(name, Binding{false, std::move(value)});
}

void Grid::set_varying(std::string_view name, std::vector<float> planes) {
    check_planes(name, planes.size());
    bind(name, Binding{true, std::move(planes)});
}

void Grid::bind_varying(std::string_view name, const float* planes, size_t count) {
    check_planes(name, count);
    bind(name, Binding{true, std::span<const float>(planes, count)});
}

void Grid::check_planes(std::string_view name, size_t count) const {
    size_t n = size_t(npoints());
    if (count == 0 || count % n != 0)
        throw UsageError(fmt::format("'{}': {} values are not a whole number of planes of {} points", name, count, n));
}

// A global bound again keeps its node in the map, so what an Execution found
// (its Binding's address) still holds: only a new name gives a new stamp.
void Grid::bind(std::string_view name, Binding b) {
    auto it = bindings_.find(name);
    if (it != bindings_.end()) {
        it->second = std::move(b);
        return;
    }
    bindings_.emplace(std::string(name), std::move(b));
    stamp_.renew();
}

void Grid::bind_output(std::string_view name, float* planes, size_t count) {
    auto it = outputs_.find(name);
    if (!planes) {
        if (it == outputs_.end()) return;
        outputs_.erase(it);
        stamp_.renew();
        return;
    }
    check_planes(name, count);
    if (it != outputs_.end()) {
        it->second = {planes, count};
        return;
    }
    outputs_.emplace(std::string(name), std::span<float>(planes, count));
    stamp_.renew();
}

void Grid::set_rates(std::string_view name, std::vector<float> d_du, std::vector<float> d_dv) {
    if (shape_.topology)
        throw UsageError(fmt::format("'{}': a grid with topology takes derivatives from neighbours, not rates", name));
    if (name == "P" || name == "u" || name == "v")
        throw UsageError(fmt::format("'{}' has its rates already: P moves by dPdu and dPdv, u and v by 1", name));
    size_t n = size_t(npoints());
    if (d_du.empty() || d_du.size() % n != 0 || d_dv.size() != d_du.size())
        throw UsageError(fmt::format("'{}': rates of {} and {} values are not equal whole planes of {} points", name,
                                     d_du.size(), d_dv.size(), n));
    rates_[std::string(name)] = Rates{std::move(d_du), std::move(d_dv)};
    stamp_.renew();
}

const Grid::Rates* Grid::find_rates(std::string_view name) const {
    auto it = rates_.find(name);
    return it == rates_.end() ? nullptr : &it->second;
}

const Grid::Binding* Grid::find(std::string_view name) const {
    auto it = bindings_.find(name);
    return it == bindings_.end() ? nullptr : &it->second;
}

}  // namespace sheen
