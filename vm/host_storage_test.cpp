// Shading in the host's storage (execute_host_storage.cpp): outputs bound
// with Grid::bind_output hold the run's values, written in place where the
// layout allows and copied otherwise; globals bound with Grid::bind_varying
// that the code only reads are read from the host's array, and one the code
// writes never changes it. The expected values are the unit square's
// (Grid::unit_square: P = (u, v, 1), N = (0, 0, -1), s = u, t = v).
#include "grid.h"
#include "run_testing.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sheen {
namespace {

using testing::Runner;

const char* kSurface = R"(
surface colours(output varying float o = 0; output uniform float k = 0) {
    Ci = color(s, t, 1) * Cs;
    Oi = Os * 0.5;
    o = s * 2;
    k = 3;
})";

// The unit square's u (= s) and v (= t) at point i of an nu-wide grid.
float u_at(int i, int nu) { return float(i % nu) / float(nu - 1); }
float v_at(int i, int nu, int nv) { return float(i / nu) / float(nv - 1); }

void expect_colours(const std::vector<float>& ci, const std::vector<float>& o, int nu, int nv) {
    int n = nu * nv;
    for (int i = 0; i < n; ++i) {
        EXPECT_FLOAT_EQ(ci[size_t(i)], u_at(i, nu)) << "point " << i;
        EXPECT_FLOAT_EQ(ci[size_t(n + i)], v_at(i, nu, nv)) << "point " << i;
        EXPECT_FLOAT_EQ(ci[size_t(2 * n + i)], 1.f) << "point " << i;
        EXPECT_FLOAT_EQ(o[size_t(i)], 2 * u_at(i, nu)) << "point " << i;
    }
}

TEST(HostStorage, VaryingOutputsAreShadedInTheHostsArrays) {
    Runner r(kSurface);
    const int nu = 5, nv = 4, n = nu * nv;
    Grid g = Grid::unit_square(nu, nv);
    std::vector<float> ci(3 * n, -1.f), oi(3 * n, -1.f), o(n, -1.f), k(n, -1.f);
    g.bind_output("Ci", ci.data(), ci.size());
    g.bind_output("Oi", oi.data(), oi.size());
    g.bind_output("o", o.data(), o.size());
    g.bind_output("k", k.data(), k.size());
    ASSERT_TRUE(r.exec->run(g));
    expect_colours(ci, o, nu, nv);
    for (float x : oi) EXPECT_FLOAT_EQ(x, 0.5f);
    for (float x : k) EXPECT_FLOAT_EQ(x, 3.f);  // uniform: its one value at every point
    // In place, not copied: the run's values are the host's arrays.
    EXPECT_EQ(r.exec->value("Ci")->f, ci.data());
    EXPECT_EQ(r.exec->value("o")->f, o.data());
    EXPECT_NE(r.exec->value("k")->f, k.data());
    // A second run writes them again (Ci is zeroed, then set).
    std::fill(ci.begin(), ci.end(), -1.f);
    std::fill(o.begin(), o.end(), -1.f);
    ASSERT_TRUE(r.exec->run(g));
    expect_colours(ci, o, nu, nv);
}

TEST(HostStorage, OutputsInPlaceInStrips) {
    ShadingOptions options;
    options.strip_points = 16;
    Runner r(kSurface, options);
    const int nu = 9, nv = 7, n = nu * nv;
    Grid g = Grid::unit_square(nu, nv);
    std::vector<float> ci(3 * n, -1.f), o(n, -1.f);
    g.bind_output("Ci", ci.data(), ci.size());
    g.bind_output("o", o.data(), o.size());
    ASSERT_TRUE(r.exec->run(g));
    EXPECT_GT(r.exec->stats().strips, 1);
    expect_colours(ci, o, nu, nv);
    EXPECT_EQ(r.exec->value("Ci")->f, ci.data());
}

TEST(HostStorage, OutputsOfDerivativeTilesAreCopied) {
    // On a batch with rates the code's derivatives come from tiles, whose
    // points are not the host's: the outputs are copied at the end.
    Runner r("surface d(output varying float o = 0) { o = Du(s) + s; Ci = Deriv(t, v); }");
    const int nu = 4, nv = 3, n = nu * nv;
    Grid g = Grid::unit_square_batch(nu, nv);
    std::vector<float> ci(3 * n, -1.f), o(n, -1.f);
    g.bind_output("Ci", ci.data(), ci.size());
    g.bind_output("o", o.data(), o.size());
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) {
        EXPECT_FLOAT_EQ(o[size_t(i)], 1.f + u_at(i, nu)) << "point " << i;  // ds/du = 1
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(ci[size_t(c * n + i)], 1.f) << "point " << i;  // dt/dv = 1
    }
    EXPECT_NE(r.exec->value("o")->f, o.data());
}

TEST(HostStorage, AnOutputTheShaderHasNoVariableForHoldsItsBinding) {
    Runner r("surface c() { Ci = 1; }");
    const int n = 6;
    Grid g = Grid::unit_square_batch(3, 2);
    std::vector<float> P(3 * n, -1.f), Oi(3 * n, -1.f), du(n, -1.f);
    g.bind_output("P", P.data(), P.size());    // bound, varying: its values
    g.bind_output("Oi", Oi.data(), Oi.size()); // unbound: zero
    g.bind_output("du", du.data(), du.size()); // bound, uniform: at every point
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) {
        EXPECT_FLOAT_EQ(P[size_t(i)], u_at(i, 3));
        EXPECT_FLOAT_EQ(P[size_t(n + i)], v_at(i, 3, 2));
        EXPECT_FLOAT_EQ(P[size_t(2 * n + i)], 1.f);
        EXPECT_FLOAT_EQ(du[size_t(i)], 0.5f);
    }
    for (float x : Oi) EXPECT_EQ(x, 0.f);
}

TEST(HostStorage, AGlobalTheCodeOnlyReadsIsReadInPlace) {
    Runner r("surface s2(output varying float o = 0) { o = s * 2 + xcomp(P); }");
    const int n = 5;
    std::vector<float> s = {0, 1, 2, 3, 4}, P(3 * n, 10.f), o(n, -1.f);
    Grid g = Grid::batch(n);
    g.bind_varying("s", s.data(), s.size());
    g.bind_varying("P", P.data(), P.size());
    g.bind_output("o", o.data(), o.size());
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(o[size_t(i)], 2.f * float(i) + 10.f);
    EXPECT_EQ(r.exec->value("s")->f, s.data());
    EXPECT_EQ(r.exec->value("P")->f, P.data());
    // A binding made again at another address is read there.
    std::vector<float> s2 = {5, 5, 5, 5, 5};
    g.bind_varying("s", s2.data(), s2.size());
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(o[size_t(i)], 20.f);
    EXPECT_EQ(r.exec->value("s")->f, s2.data());
    // A copy bound instead (Grid::set_varying) is the grid's own: copied in.
    g.set_varying("s", {1, 1, 1, 1, 1});
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) EXPECT_FLOAT_EQ(o[size_t(i)], 12.f);
    EXPECT_NE(r.exec->value("s")->f, s2.data());
}

TEST(HostStorage, AGlobalTheCodeWritesLeavesTheHostsArrayAlone) {
    Runner r("displacement d() { P = P + N * 0.5; N = calculatenormal(P); }");
    const int nu = 3, nv = 3, n = nu * nv;
    Grid square = Grid::unit_square(nu, nv);
    std::vector<float> P(square.find("P")->values.begin(), square.find("P")->values.end());
    const std::vector<float> before = P;
    Grid g = Grid::unit_square(nu, nv);
    g.bind_varying("P", P.data(), P.size());
    ASSERT_TRUE(r.exec->run(g));
    EXPECT_EQ(P, before);
    EXPECT_FLOAT_EQ(r.exec->value("P")->at(2, 4), 0.5f);  // z = 1 - 0.5
    // Bound as its output too, at the same address: displaced in place.
    g.bind_output("P", P.data(), P.size());
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) {
        EXPECT_FLOAT_EQ(P[size_t(i)], before[size_t(i)]);
        EXPECT_FLOAT_EQ(P[size_t(2 * n + i)], 0.5f);
    }
    EXPECT_EQ(r.exec->value("P")->f, P.data());
}

TEST(HostStorage, AnInputThatAnOutputOverlapsIsCopiedIn) {
    // o is written before I is read: read in place, I's x would be o's 7.
    Runner r("surface w(output varying float o = 0) { o = 7; Ci = color(xcomp(I), 0, 0); }");
    const int n = 4;
    std::vector<float> I(3 * n, 2.f);
    Grid g = Grid::batch(n);
    g.bind_varying("I", I.data(), I.size());
    g.bind_output("o", I.data(), n);  // I's first plane
    std::vector<float> ci(3 * n);
    g.bind_output("Ci", ci.data(), ci.size());
    ASSERT_TRUE(r.exec->run(g));
    for (int i = 0; i < n; ++i) {
        EXPECT_FLOAT_EQ(ci[size_t(i)], 2.f);
        EXPECT_FLOAT_EQ(I[size_t(i)], 7.f);
    }
}

TEST(HostStorage, OutputsMoveWithTheirBindingAndLeaveWithTheGrid) {
    Runner r(kSurface);
    const int nu = 3, nv = 2, n = nu * nv;
    Grid g = Grid::unit_square(nu, nv);
    std::vector<float> a(3 * n, -1.f), b(3 * n, -1.f), o(n);
    g.bind_output("Ci", a.data(), a.size());
    g.bind_output("o", o.data(), o.size());
    ASSERT_TRUE(r.exec->run(g));
    expect_colours(a, o, nu, nv);
    // Bound again elsewhere: the next run writes there, not in the old array.
    std::fill(a.begin(), a.end(), -1.f);
    g.bind_output("Ci", b.data(), b.size());
    ASSERT_TRUE(r.exec->run(g));
    expect_colours(b, o, nu, nv);
    for (float x : a) EXPECT_EQ(x, -1.f);
    // Another grid, without outputs: the Execution's own storage again.
    Grid plain = Grid::unit_square(nu, nv);
    std::fill(b.begin(), b.end(), -1.f);
    ASSERT_TRUE(r.exec->run(plain));
    for (float x : b) EXPECT_EQ(x, -1.f);
    EXPECT_FLOAT_EQ(r.exec->value("Ci")->at(0, 1), 0.5f);
    // Unbound: the same grid no longer writes there.
    g.bind_output("Ci", nullptr, 0);
    ASSERT_TRUE(r.exec->run(g));
    for (float x : b) EXPECT_EQ(x, -1.f);
}

TEST(HostStorage, AnOutputOfTheWrongSizeIsRefused) {
    Runner r(kSurface);
    Grid g = Grid::unit_square(2, 2);
    std::vector<float> one_plane(4), strings(4);
    EXPECT_THROW(g.bind_output("Ci", one_plane.data(), 3), UsageError);  // not whole planes
    g.bind_output("Ci", one_plane.data(), one_plane.size());
    try {
        r.exec->run(g);
        ADD_FAILURE() << "a one-plane Ci ran";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("output 'Ci' needs 3 values per point"), std::string::npos) << e.what();
    }
    Runner str("surface n(output varying string name = \"x\") { name = \"y\"; }");
    Grid h = Grid::unit_square(2, 2);
    h.bind_output("name", strings.data(), strings.size());
    EXPECT_THROW(str.exec->run(h), UsageError);
    EXPECT_THROW(str.exec->run(h), UsageError);  // and again: a refused grid is not taken as planned
}

}  // namespace
}  // namespace sheen
