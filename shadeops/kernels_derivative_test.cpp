// Tests of the derivative kernels. Known answers are worked out by hand from
// the stencils (docs/derivatives.md); filterstep is checked against a
// numerical integration of each filter done here, independent of the
// kernel's closed forms; the accuracy on curved surfaces comes from
// bench/derivative_accuracy.cpp, the program behind the published table.
#define SHEEN_DERIVATIVE_ACCURACY_NO_MAIN
#include "../bench/derivative_accuracy.cpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sheen {
namespace {

using testing::TestArg;
using testing::TestServices;

const TypeDesc kFloat(BaseType::Float), kString(BaseType::String), kColor(BaseType::Color),
    kPoint(BaseType::Point), kVector(BaseType::Vector), kNormal(BaseType::Normal);
const float kInf = std::numeric_limits<float>::infinity(), kNaN = std::numeric_limits<float>::quiet_NaN();

GridShape grid(int nu, int nv) { return GridShape{nu, nv, true}; }

// Values at the points of an nu x nv grid, u varying fastest.
template <class F>
TestArg grid_floats(int nu, int nv, F f) {
    std::vector<float> v;
    for (int iv = 0; iv < nv; ++iv)
        for (int iu = 0; iu < nu; ++iu) v.push_back(float(f(iu, iv)));
    return TestArg::varying_floats(v);
}

// Binds uniform du and dv; the args must outlive the kernel runs.
struct Spacing {
    TestArg du, dv;
    Spacing(TestServices& s, float u, float v) : du(TestArg::uniform(kFloat, {u})), dv(TestArg::uniform(kFloat, {v})) {
        s.globals["du"] = du.view();
        s.globals["dv"] = dv.view();
    }
};

// op(x) for a one-operand kernel with a varying float result.
std::vector<float> run1(const char* op, TestArg& x, TestServices& s, GridShape g, int n) {
    TestArg r = TestArg::result(kFloat, true, n);
    testing::run_kernel(op, {&r, &x}, s, n, nullptr, g);
    return r.floats;
}

TEST(DerivativeKernels, StencilsKnownAnswer) {
    // x = iu^3 + 10 iv^2 on 4 x 3 points; by hand from the stencils with
    // du = 0.5: u values 0 1 8 27 give -4 8 26 50; dv = 2: v values 0 10 40 give 0 10 20.
    TestServices s;
    Spacing h(s, 0.5f, 2.f);
    TestArg x = grid_floats(4, 3, [](int iu, int iv) { return iu * iu * iu + 10 * iv * iv; });
    std::vector<float> du = run1("Du", x, s, grid(4, 3), 12), dv = run1("Dv", x, s, grid(4, 3), 12);
    for (int iv = 0; iv < 3; ++iv)
        for (int iu = 0; iu < 4; ++iu) {
            EXPECT_EQ(du[size_t(iv * 4 + iu)], (std::vector<float>{-4, 8, 26, 50})[size_t(iu)]);
            EXPECT_EQ(dv[size_t(iv * 4 + iu)], (std::vector<float>{0, 10, 20})[size_t(iv)]);
        }
}

TEST(DerivativeKernels, DefaultSpacingIsOneOverPointsMinusOne) {
    TestServices s;  // no du or dv bound
    TestArg x = grid_floats(5, 3, [](int iu, int iv) { return iu / 4.0 + 3 * iv / 2.0; });
    for (float d : run1("Du", x, s, grid(5, 3), 15)) EXPECT_FLOAT_EQ(d, 1.f);
    for (float d : run1("Dv", x, s, grid(5, 3), 15)) EXPECT_FLOAT_EQ(d, 3.f);
}

TEST(DerivativeKernels, TwoPointsFirstOrderOnePointZero) {
    TestServices s;
    Spacing h(s, 1.f, 1.f);
    TestArg x = grid_floats(2, 1, [](int iu, int) { return (iu + 1) * (iu + 1); });  // 1 4
    EXPECT_EQ(run1("Du", x, s, grid(2, 1), 2), (std::vector<float>{3, 3}));
    EXPECT_EQ(run1("Dv", x, s, grid(2, 1), 2), (std::vector<float>{0, 0}));
}

TEST(DerivativeKernels, VaryingSpacing) {
    TestServices s;
    TestArg du = TestArg::varying_floats({1, 2, 4}), dv = TestArg::uniform(kFloat, {1});
    s.globals["du"] = du.view();
    s.globals["dv"] = dv.view();
    TestArg x = grid_floats(3, 1, [](int iu, int) { return 2 * iu; });
    EXPECT_EQ(run1("Du", x, s, grid(3, 1), 3), (std::vector<float>{2, 1, 0.5f}));
}

TEST(DerivativeKernels, TriplesUnderMaskUseInactiveNeighbours) {
    TestServices s;
    Spacing h(s, 1.f, 1.f);
    TestArg c = TestArg::varying_points(kColor, {{0, 0, 0}, {1, 2, 3}, {4, 8, 12}});
    TestArg r = TestArg::varying_points(kColor, {{7, 7, 7}, {7, 7, 7}, {7, 7, 7}});
    std::vector<uint8_t> mask{0, 1, 0};
    testing::run_kernel("Du", {&r, &c}, s, 3, &mask, grid(3, 1));
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(r.get(k, 0), 7.f);
        EXPECT_EQ(r.get(k, 1), 2.f * float(k + 1));  // (x2 - x0) / 2 from the inactive points
        EXPECT_EQ(r.get(k, 2), 7.f);
    }
}

TEST(DerivativeKernels, NormalAndVectorOperands) {
    TestServices s;
    Spacing h(s, 1.f, 0.5f);
    for (TypeDesc t : {kPoint, kVector, kNormal}) {
        TestArg p = TestArg::varying_points(t, {{0, 0, 0}, {1, 0, 0}, {0, 1, 2}, {1, 1, 2}});
        TestArg r = TestArg::result(t, true, 4);
        testing::run_kernel("Dv", {&r, &p}, s, 4, nullptr, grid(2, 2));
        EXPECT_EQ(r.floats, (std::vector<float>{0, 0, 0, 0, 2, 2, 2, 2, 4, 4, 4, 4}));
    }
}

TEST(DerivativeKernels, UniformOperandFlatBatchAndZeroSpacingGiveZero) {
    TestServices s;
    TestArg u = TestArg::uniform(kFloat, {5});
    EXPECT_EQ(run1("Du", u, s, grid(2, 2), 4), (std::vector<float>{0, 0, 0, 0}));
    TestArg ur = TestArg::result(kFloat, false, 1);
    testing::run_kernel("Dv", {&ur, &u}, s, 4, nullptr, grid(2, 2));
    EXPECT_EQ(ur.floats[0], 0.f);
    TestArg x = TestArg::varying_floats({1, 2, 5, 9});
    EXPECT_EQ(run1("Du", x, s, GridShape{4, 1, false}, 4), (std::vector<float>{0, 0, 0, 0}));
    EXPECT_EQ(run1("Du", x, s, GridShape{3, 1, true}, 4), (std::vector<float>{0, 0, 0, 0}));  // 3 != 4 points
    for (float bad : {0.f, kInf, kNaN}) {
        Spacing h(s, bad, 1.f);
        EXPECT_EQ(run1("Du", x, s, grid(4, 1), 4), (std::vector<float>{0, 0, 0, 0})) << bad;
    }
}

TEST(DerivativeKernels, TilesAreIndependentTwoByTwoGrids) {
    // Three 2 x 2 tiles stored one after the other, as a flat batch's
    // derivative tiles are: each takes the n = 2 stencil over its own points.
    TestServices s;
    Spacing h(s, 0.5f, 0.25f);
    TestArg x = TestArg::varying_floats({0, 1, 2, 3, 10, 10, 11, 11, -1, 5, -1, 5});
    GridShape tiles{2, 2, true, 3, true};
    EXPECT_EQ(run1("Du", x, s, tiles, 12), (std::vector<float>{2, 2, 2, 2, 0, 0, 0, 0, 12, 12, 12, 12}));
    EXPECT_EQ(run1("Dv", x, s, tiles, 12), (std::vector<float>{8, 8, 8, 8, 4, 4, 4, 4, 0, 0, 0, 0}));
    tiles.tiles = 2;  // 8 points described, 12 shaded: no topology to trust
    EXPECT_EQ(run1("Du", x, s, tiles, 12), std::vector<float>(12, 0.f));
}

TEST(DerivativeKernels, ExtremeValues) {
    TestServices s;
    Spacing h(s, 1.f, 1.f);
    TestArg huge = TestArg::varying_floats({-3e38f, 3e38f, -3e38f});
    std::vector<float> d = run1("Du", huge, s, grid(3, 1), 3);
    EXPECT_EQ(d, (std::vector<float>{kInf, 0, -kInf}));  // 1.2e39 overflows; never inf - inf
    TestArg tiny = TestArg::varying_floats({0, 1e-40f, 2 * 1e-40f});  // denormals are kept
    EXPECT_EQ(run1("Du", tiny, s, grid(3, 1), 3)[1], 1e-40f);
    TestArg nan = TestArg::varying_floats({0, 1, kNaN, 3, 4});
    d = run1("Du", nan, s, grid(5, 1), 5);
    // A NaN spoils every stencil that reads it: both edges (they read x2) and its neighbours.
    for (int i : {0, 1, 3, 4}) EXPECT_TRUE(std::isnan(d[size_t(i)])) << i;
    EXPECT_EQ(d[2], 1.f);
}

TEST(DerivativeKernels, DerivIsTheSpecsSum) {
    TestServices s;
    Spacing h(s, 0.25f, 0.5f);
    // den = u + v and num = den^2 (quadratic: exact stencils): each term is 2 den.
    auto den_of = [](int iu, int iv) { return 0.25 * iu + 0.5 * iv; };
    TestArg den = grid_floats(3, 3, den_of);
    TestArg num = grid_floats(3, 3, [&](int iu, int iv) { return den_of(iu, iv) * den_of(iu, iv); });
    TestArg r = TestArg::result(kFloat, true, 9);
    testing::run_kernel("Deriv", {&r, &num, &den}, s, 9, nullptr, grid(3, 3));
    for (int i = 0; i < 9; ++i) EXPECT_FLOAT_EQ(r.floats[size_t(i)], 4 * float(den_of(i % 3, i / 3))) << i;
}

TEST(DerivativeKernels, DerivZeroDenominatorTermIsZeroAndRatiosAreBounded) {
    TestServices s;
    Spacing h(s, 1.f, 1.f);
    TestArg den = grid_floats(3, 2, [](int iu, int) { return iu * 1e-30; });  // Dv(den) = 0
    TestArg num = TestArg::varying_points(kVector, {{0, 0, 0}, {1, 1e10f, 0}, {2, 2e10f, 0}, {0, 5, 0},
                                                    {1, 1e10f + 5, 0}, {2, 2e10f + 5, 0}});
    TestArg r = TestArg::result(kVector, true, 6);
    testing::run_kernel("Deriv", {&r, &num, &den}, s, 6, nullptr, grid(3, 2));
    for (int i = 0; i < 6; ++i) {
        EXPECT_FLOAT_EQ(r.get(0, i), 1e30f);
        EXPECT_EQ(r.get(1, i), std::numeric_limits<float>::max());  // 1e40 clamped
        EXPECT_EQ(r.get(2, i), 0.f);
    }
    TestArg uniform_den = TestArg::uniform(kFloat, {3});
    testing::run_kernel("Deriv", {&r, &num, &uniform_den}, s, 6, nullptr, grid(3, 2));
    for (float x : r.floats) EXPECT_EQ(x, 0.f);
}

TEST(DerivativeKernels, AreaAndNormalOfAPlane) {
    TestServices s;
    Spacing h(s, 0.5f, 0.25f);
    // P = (2 u, 3 v, 0) at u = 0.5 iu, v = 0.25 iv: dP/du = (2,0,0), dP/dv = (0,3,0).
    std::vector<std::vector<float>> pts;
    for (int iv = 0; iv < 3; ++iv)
        for (int iu = 0; iu < 3; ++iu) pts.push_back({float(iu), 0.75f * float(iv), 0});
    TestArg P = TestArg::varying_points(kPoint, pts);
    for (float a : run1("area", P, s, grid(3, 3), 9)) EXPECT_FLOAT_EQ(a, 2 * 3 * 0.5f * 0.25f);
    TestArg n = TestArg::result(kNormal, true, 9);
    testing::run_kernel("calculatenormal", {&n, &P}, s, 9, nullptr, grid(3, 3));
    for (int i = 0; i < 9; ++i) {
        EXPECT_EQ(n.get(0, i), 0.f);
        EXPECT_EQ(n.get(1, i), 0.f);
        EXPECT_FLOAT_EQ(n.get(2, i), 6.f);  // dP/du x dP/dv: +z, not normalized
    }
}

TEST(DerivativeKernels, AreaAndNormalDegenerate) {
    TestServices s;
    TestArg line = TestArg::varying_points(kPoint, {{0, 0, 0}, {1, 1, 1}, {0, 0, 0}, {1, 1, 1}});
    EXPECT_EQ(run1("area", line, s, grid(2, 2), 4), (std::vector<float>{0, 0, 0, 0}));
    TestArg n = TestArg::result(kNormal, true, 4);
    testing::run_kernel("calculatenormal", {&n, &line}, s, 4, nullptr, grid(2, 2));
    for (float x : n.floats) EXPECT_EQ(x, 0.f);
    EXPECT_EQ(run1("area", line, s, GridShape{4, 1, false}, 4), (std::vector<float>{0, 0, 0, 0}));
}

TEST(DerivativeKernels, FilterwidthFloatAndPointUnderMask) {
    TestServices s;
    Spacing h(s, 0.5f, 0.25f);
    TestArg x = grid_floats(2, 2, [](int iu, int iv) { return 3 * iu - 5 * iv; });  // Du*du = 3, Dv*dv = -5
    EXPECT_EQ(run1("filterwidth", x, s, grid(2, 2), 4), (std::vector<float>{8, 8, 8, 8}));
    TestArg p = TestArg::varying_points(kPoint, {{0, 0, 0}, {1, -2, 0}, {0, 4, 1}, {1, 2, 1}});
    TestArg r = TestArg::varying_points(kVector, {{9, 9, 9}, {9, 9, 9}, {9, 9, 9}, {9, 9, 9}});
    std::vector<uint8_t> mask{1, 1, 0, 1};
    testing::run_kernel("filterwidth", {&r, &p}, s, 4, &mask, grid(2, 2));
    for (int i : {0, 1, 3}) EXPECT_EQ((std::vector<float>{r.get(0, i), r.get(1, i), r.get(2, i)}),
                                      (std::vector<float>{1, 6, 1}));
    EXPECT_EQ(r.get(0, 2), 9.f);
}

// --- filterstep ---

// The filters' weights over t in [-1/2, 1/2] of the footprint, written from
// their definitions, not from the kernel's integrals.
double weight(const std::string& filter, double t) {
    if (filter == "box") return 1;
    if (filter == "triangle") return 1 - std::fabs(2 * t);
    if (filter == "gaussian") return std::exp(-2 * (2 * t) * (2 * t));
    double x = std::fabs(4 * t);  // catmull-rom
    return x < 1 ? 1.5 * x * x * x - 2.5 * x * x + 1 : -0.5 * x * x * x + 2.5 * x * x - 4 * x + 2;
}

// The weighted share of the footprint [c - w/2, c + w/2] at or above the
// edge, by Simpson's rule on 20000 panels; clamped like the kernel.
double integrated_step(const std::string& filter, double edge, double c, double w) {
    auto simpson = [&](double a, double b) {
        const int n = 20000;
        double h = (b - a) / n, sum = weight(filter, a) + weight(filter, b);
        for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * weight(filter, a + k * h);
        return sum * h / 3;
    };
    double from = std::clamp((edge - c) / w, -0.5, 0.5);
    return std::clamp(simpson(from, 0.5) / simpson(-0.5, 0.5), 0.0, 1.0);
}

// filterstep over operands `ops` (edge, s1[, s2], options...), uniform.
float filterstep1(TestServices& s, std::vector<TestArg> ops) {
    TestArg r = TestArg::result(kFloat, false, 1);
    std::vector<TestArg*> all{&r};
    for (auto& a : ops) all.push_back(&a);
    testing::run_kernel("filterstep", all, s);
    return r.floats[0];
}

TestArg f(float x) { return TestArg::uniform(kFloat, {x}); }
TestArg str(std::string_view x) { return TestArg::uniform_string(x); }

TEST(DerivativeKernels, FilterstepIntervalMatchesNumericalIntegration) {
    TestServices s;
    for (const char* filter : {"box", "triangle", "catmull-rom", "gaussian"})
        for (float edge : {-0.2f, 0.f, 0.1f, 0.3f, 0.45f, 0.5f, 0.55f, 0.7f, 0.9f, 1.f, 1.3f}) {
            float got = filterstep1(s, {f(edge), f(0), f(1), str("filter"), str(filter)});
            EXPECT_NEAR(got, integrated_step(filter, edge, 0.5, 1), 2e-7) << filter << " " << edge;
        }
    EXPECT_TRUE(s.errors.empty());
}

TEST(DerivativeKernels, FilterstepDefaultsAndWidth) {
    TestServices s;
    float edge = 0.4f;
    EXPECT_FLOAT_EQ(filterstep1(s, {f(edge), f(0), f(1)}), float(integrated_step("catmull-rom", edge, 0.5, 1)));
    // s2 < s1 is the same interval; "width" 2 doubles it about its centre.
    EXPECT_FLOAT_EQ(filterstep1(s, {f(edge), f(1), f(0), str("filter"), str("box")}), 0.6f);
    EXPECT_FLOAT_EQ(filterstep1(s, {f(edge), f(0), f(1), str("width"), f(2), str("filter"), str("box")}), 0.55f);
    EXPECT_FLOAT_EQ(filterstep1(s, {f(edge), f(0), f(1), str("swidth"), f(-2), str("filter"), str("box")}), 0.55f);
    EXPECT_TRUE(s.errors.empty());
}

TEST(DerivativeKernels, FilterstepCatmullRomOvershootIsClamped) {
    TestServices s;
    // At 3/8 of the footprint from the centre the cubic's integral passes 1 (by 1/24 at most).
    EXPECT_EQ(filterstep1(s, {f(0.875f), f(0), f(1)}), 0.f);
    EXPECT_EQ(filterstep1(s, {f(0.125f), f(0), f(1)}), 1.f);
}

TEST(DerivativeKernels, FilterstepExtremes) {
    TestServices s;
    EXPECT_EQ(filterstep1(s, {f(1), f(1), f(1)}), 1.f);      // zero width: step(1, 1)
    EXPECT_EQ(filterstep1(s, {f(1), f(0.5f), f(0.5f)}), 0.f);
    EXPECT_EQ(filterstep1(s, {f(0.5f), f(0), f(1), str("width"), f(0)}), 1.f);
    EXPECT_TRUE(std::isnan(filterstep1(s, {f(kNaN), f(0), f(1)})));
    EXPECT_TRUE(std::isnan(filterstep1(s, {f(0), f(kNaN), f(1)})));
    EXPECT_EQ(filterstep1(s, {f(-kInf), f(0), f(1)}), 1.f);
    EXPECT_EQ(filterstep1(s, {f(kInf), f(0), f(1)}), 0.f);
    EXPECT_FLOAT_EQ(filterstep1(s, {f(0), f(-1e30f), f(1e30f)}), 0.5f);
    EXPECT_TRUE(std::isnan(filterstep1(s, {f(kInf), f(0), f(kInf)})));  // inf - inf: no answer
    EXPECT_EQ(filterstep1(s, {f(1e-30f), f(0), f(1e-30f), str("filter"), str("box")}), 0.f);
    EXPECT_FLOAT_EQ(filterstep1(s, {f(0.5e-30f), f(0), f(1e-30f), str("filter"), str("box")}), 0.5f);
    EXPECT_TRUE(s.errors.empty());
}

TEST(DerivativeKernels, FilterstepBadOptionsAreErrors) {
    TestServices s;
    EXPECT_FLOAT_EQ(filterstep1(s, {f(0.4f), f(0), f(1), str("filter"), str("sinc")}),
                    float(integrated_step("catmull-rom", 0.4, 0.5, 1)));
    EXPECT_FLOAT_EQ(filterstep1(s, {f(0.4f), f(0), f(1), str("blur"), f(3), str("filter"), str("box")}), 0.6f);
    ASSERT_EQ(s.errors.size(), 2u);
    EXPECT_EQ(s.errors[0], "filterstep: unknown filter \"sinc\", using catmull-rom");
    EXPECT_EQ(s.errors[1], "filterstep: unknown option \"blur\" (of type float) ignored");
}

TEST(DerivativeKernels, FilterstepFootprintFromDerivatives) {
    TestServices s;
    Spacing h(s, 0.5f, 0.5f);
    // s1 = iu - iv/2 over 3 x 2 points: |Du(s1) du| + |Dv(s1) dv| = 1 + 0.5: box ramps over 1.5.
    TestArg s1 = grid_floats(3, 2, [](int iu, int iv) { return iu - 0.5 * iv; });
    TestArg edge = f(0.6f), option = str("filter"), box = str("box");
    TestArg r = TestArg::varying_floats({9, 9, 9, 9, 9, 9});
    std::vector<uint8_t> mask{1, 1, 1, 1, 0, 1};
    testing::run_kernel("filterstep", {&r, &edge, &s1, &option, &box}, s, 6, &mask, grid(3, 2));
    for (int i : {0, 1, 2, 3, 5}) {
        double c = (i % 3) - 0.5 * (i / 3);
        EXPECT_FLOAT_EQ(r.floats[size_t(i)], float(std::clamp((c + 0.75 - 0.6) / 1.5, 0.0, 1.0))) << i;
    }
    EXPECT_EQ(r.floats[4], 9.f);
    // Without topology the footprint is empty: the plain step.
    testing::run_kernel("filterstep", {&r, &edge, &s1}, s, 6, nullptr, GridShape{6, 1, false});
    EXPECT_EQ(r.floats, (std::vector<float>{0, 1, 1, 0, 0, 1}));
}

TEST(DerivativeKernels, FilterstepVaryingOptions) {
    TestServices s;
    TestArg r = TestArg::result(kFloat, true, 2), edge = TestArg::varying_floats({0.4f, 0.4f});
    TestArg s1 = f(0), s2 = f(1), name = str("filter"), wname = str("width");
    TestArg filters{kString, true, 2, {}, {intern("box"), intern("triangle")}};
    TestArg widths = TestArg::varying_floats({1, 2});
    testing::run_kernel("filterstep", {&r, &edge, &s1, &s2, &name, &filters, &wname, &widths}, s, 2);
    EXPECT_FLOAT_EQ(r.floats[0], 0.6f);
    EXPECT_FLOAT_EQ(r.floats[1], float(integrated_step("triangle", 0.4, 0.5, 2)));
}

// --- accuracy on curved surfaces (the table in docs/derivatives.md) ---

TEST(DerivativeKernels, SecondOrderConvergenceOnCurvedSurfaces) {
    using namespace accuracy;
    const auto& ns = densities();
    for (const Surface& surface : surfaces()) {
        if (std::string(surface.name).find("x = u") != std::string::npos) continue;  // exact: below
        for (Quantity q : {Quantity::Du, Quantity::Dv, Quantity::Normal, Quantity::Area}) {
            Errors previous = measure(surface, q, ns[0]);
            for (size_t k = 1; k < ns.size(); ++k) {
                Errors e = measure(surface, q, ns[k]);
                double lo = ns[k] >= 32 ? 1.9 : 1.5, hi = ns[k] >= 32 ? 2.1 : 3.0;
                for (double p : {order(previous.rel_inner, e.rel_inner, ns[k - 1], ns[k]),
                                 order(previous.rel_edge, e.rel_edge, ns[k - 1], ns[k])}) {
                    EXPECT_GT(p, lo) << surface.name << " " << quantity_name(q) << " " << ns[k];
                    EXPECT_LT(p, hi) << surface.name << " " << quantity_name(q) << " " << ns[k];
                }
                previous = e;
            }
        }
    }
}

TEST(DerivativeKernels, QuadraticSurfaceIsExactToRounding) {
    using namespace accuracy;
    const Surface saddle = surfaces()[1];
    for (Quantity q : {Quantity::Du, Quantity::Dv, Quantity::Normal, Quantity::Area})
        for (int n : densities()) {
            Errors e = measure(saddle, q, n);
            EXPECT_LT(std::max(e.rel_inner, e.rel_edge), kRoundingLevel) << quantity_name(q) << " " << n;
        }
}

}  // namespace
}  // namespace sheen
