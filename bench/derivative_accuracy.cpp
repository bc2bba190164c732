// The accuracy of the derivative kernels (Du, Dv, calculatenormal, area) on
// grids of 4x4 to 64x64 points over three surfaces with known derivatives.
// Prints the error table of docs/derivatives.md:
//
//   derivative_accuracy > table.md
//
// shadeops/kernels_derivative_test.cpp includes this file (with
// SHEEN_DERIVATIVE_ACCURACY_NO_MAIN) to check the convergence the table shows.
#include "../shadeops/kernel_testing.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace sheen::accuracy {

struct Vec3 {
    double x, y, z;
};

inline Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double length(Vec3 a) { return std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); }

// A parametric surface over [u0, u1] x [v0, v1] with its exact partials.
struct Surface {
    const char* name;
    double u0, u1, v0, v1;
    std::function<Vec3(double, double)> P, Pu, Pv;
};

inline std::vector<Surface> surfaces() {
    const double pi = 3.14159265358979323846;
    return {
        {"sphere", 0.25, 0.75, 0.05, 0.3,
         [=](double u, double v) {
             return Vec3{std::sin(pi * u) * std::cos(2 * pi * v), std::sin(pi * u) * std::sin(2 * pi * v),
                         std::cos(pi * u)};
         },
         [=](double u, double v) {
             return Vec3{pi * std::cos(pi * u) * std::cos(2 * pi * v), pi * std::cos(pi * u) * std::sin(2 * pi * v),
                         -pi * std::sin(pi * u)};
         },
         [=](double u, double v) {
             return Vec3{-2 * pi * std::sin(pi * u) * std::sin(2 * pi * v),
                         2 * pi * std::sin(pi * u) * std::cos(2 * pi * v), 0};
         }},
        // z = x^2 - y^2 over x = u, y = v: quadratic, so every stencil is exact.
        {"saddle (x = u, y = v)", -1, 1, -1, 1, [](double u, double v) { return Vec3{u, v, u * u - v * v}; },
         [](double u, double) { return Vec3{1, 0, 2 * u}; }, [](double, double v) { return Vec3{0, 1, -2 * v}; }},
        // The same saddle in polar parameters, r = exp(u) and angle 2 pi v: z = r^2 cos(2 angle).
        {"saddle (polar)", -0.7, 0, 0, 0.25,
         [=](double u, double v) {
             double r = std::exp(u), a = 2 * pi * v;
             return Vec3{r * std::cos(a), r * std::sin(a), r * r * std::cos(2 * a)};
         },
         [=](double u, double v) {
             double r = std::exp(u), a = 2 * pi * v;
             return Vec3{r * std::cos(a), r * std::sin(a), 2 * r * r * std::cos(2 * a)};
         },
         [=](double u, double v) {
             double r = std::exp(u), a = 2 * pi * v;
             return Vec3{-2 * pi * r * std::sin(a), 2 * pi * r * std::cos(a), -4 * pi * r * r * std::sin(2 * a)};
         }},
    };
}

enum class Quantity { Du, Dv, Normal, Area };
inline const char* quantity_name(Quantity q) {
    static const char* names[] = {"Du(P)", "Dv(P)", "calculatenormal(P)", "area(P)"};
    return names[int(q)];
}

// The largest errors at the points inside the grid and on its border.
struct Errors {
    double abs_inner = 0, rel_inner = 0, abs_edge = 0, rel_edge = 0;
};

// The kernel's values of a quantity at every point of an n x n grid.
inline std::vector<Vec3> computed(const Surface& s, Quantity q, int n) {
    using testing::TestArg;
    const double du = (s.u1 - s.u0) / (n - 1), dv = (s.v1 - s.v0) / (n - 1);
    std::vector<std::vector<float>> points;
    for (int iv = 0; iv < n; ++iv)
        for (int iu = 0; iu < n; ++iu) {
            Vec3 p = s.P(s.u0 + iu * du, s.v0 + iv * dv);
            points.push_back({float(p.x), float(p.y), float(p.z)});
        }
    TestArg P = TestArg::varying_points(TypeDesc(BaseType::Point), points);
    TestArg du_arg = TestArg::uniform(TypeDesc(BaseType::Float), {float(du)});
    TestArg dv_arg = TestArg::uniform(TypeDesc(BaseType::Float), {float(dv)});
    testing::TestServices services;
    services.globals["du"] = du_arg.view();
    services.globals["dv"] = dv_arg.view();
    static const char* ops[] = {"Du", "Dv", "calculatenormal", "area"};
    TypeDesc type(q == Quantity::Area ? BaseType::Float : q == Quantity::Normal ? BaseType::Normal : BaseType::Point);
    TestArg r = TestArg::result(type, true, n * n);
    testing::run_kernel(ops[int(q)], {&r, &P}, services, n * n, nullptr, GridShape{n, n, true});
    std::vector<Vec3> out;
    for (int i = 0; i < n * n; ++i)
        out.push_back(q == Quantity::Area ? Vec3{r.get(0, i), 0, 0} : Vec3{r.get(0, i), r.get(1, i), r.get(2, i)});
    return out;
}

// The exact value of a quantity at (u, v) on a grid of spacing du, dv.
inline Vec3 exact(const Surface& s, Quantity q, double u, double v, double du, double dv) {
    switch (q) {
    case Quantity::Du: return s.Pu(u, v);
    case Quantity::Dv: return s.Pv(u, v);
    case Quantity::Normal: return cross(s.Pu(u, v), s.Pv(u, v));
    case Quantity::Area: return {length(cross(s.Pu(u, v), s.Pv(u, v))) * du * dv, 0, 0};
    }
    return {};
}

inline Errors measure(const Surface& s, Quantity q, int n) {
    const double du = (s.u1 - s.u0) / (n - 1), dv = (s.v1 - s.v0) / (n - 1);
    std::vector<Vec3> got = computed(s, q, n);
    Errors e;
    for (int iv = 0; iv < n; ++iv)
        for (int iu = 0; iu < n; ++iu) {
            Vec3 want = exact(s, q, s.u0 + iu * du, s.v0 + iv * dv, du, dv), g = got[size_t(iv * n + iu)];
            double err = length({g.x - want.x, g.y - want.y, g.z - want.z}), rel = err / length(want);
            bool edge = iu == 0 || iv == 0 || iu == n - 1 || iv == n - 1;
            double& a = edge ? e.abs_edge : e.abs_inner;
            double& r = edge ? e.rel_edge : e.rel_inner;
            a = std::max(a, err), r = std::max(r, rel);
        }
    return e;
}

inline const std::vector<int>& densities() {
    static const std::vector<int> d{4, 8, 16, 32, 64};
    return d;
}

// The order of convergence from a grid of n1 to one of n2 points a side:
// log(e1 / e2) / log(h1 / h2), 2 for a second-order stencil.
inline double order(double e1, double e2, int n1, int n2) {
    return std::log(e1 / e2) / std::log(double(n2 - 1) / double(n1 - 1));
}

// Relative errors below this are float rounding, not the stencils' truncation.
constexpr double kRoundingLevel = 1e-5;

}  // namespace sheen::accuracy

#ifndef SHEEN_DERIVATIVE_ACCURACY_NO_MAIN
int main() {
    using namespace sheen::accuracy;
    std::printf("| surface | quantity | grid | max abs inner | max rel inner | order inner "
                "| max abs edge | max rel edge | order edge |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|\n");
    for (const Surface& s : surfaces())
        for (Quantity q : {Quantity::Du, Quantity::Dv, Quantity::Normal, Quantity::Area}) {
            Errors previous;
            int previous_n = 0;
            for (int n : densities()) {
                Errors e = measure(s, q, n);
                auto order_text = [&](double e1, double e2) -> std::string {
                    if (!previous_n) return "";
                    if (e2 < kRoundingLevel) return "rounding";
                    char buf[16];
                    std::snprintf(buf, sizeof buf, "%.2f", order(e1, e2, previous_n, n));
                    return buf;
                };
                std::string inner = order_text(previous.rel_inner, e.rel_inner);
                std::string edge = order_text(previous.rel_edge, e.rel_edge);
                std::printf("| %s | %s | %dx%d | %.2e | %.2e | %s | %.2e | %.2e | %s |\n", s.name, quantity_name(q), n,
                            n, e.abs_inner, e.rel_inner, inner.c_str(), e.abs_edge, e.rel_edge, edge.c_str());
                previous = e, previous_n = n;
            }
        }
}
#endif
