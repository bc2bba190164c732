// Known-answer tests of the geometry kernels (kernels_geometry.cpp) and of
// the matrix helpers (matrix_math.h). Reference values are analytic unless a
// comment says how they were computed.
#include "kernel_testing.h"
#include "matrix_math.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace sheen {
namespace {

using testing::run_kernel;
using testing::TestArg;
using testing::TestServices;

const TypeDesc kF(BaseType::Float), kP(BaseType::Point), kV(BaseType::Vector), kN(BaseType::Normal),
    kM(BaseType::Matrix), kS(BaseType::String);
const float kPi = 3.14159265358979f;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

TestArg u(TypeDesc t, std::vector<float> v) { return TestArg::uniform(t, std::move(v)); }
TestArg str(const char* s) { return TestArg::uniform_string(s); }

// Runs op on uniform operands and returns the uniform result's components.
std::vector<float> eval(const std::string& op, TypeDesc result, std::vector<TestArg> args,
                        TestServices* services = nullptr) {
    TestServices local;
    TestArg r = TestArg::result(result, false, 1);
    std::vector<TestArg*> operands{&r};
    for (TestArg& a : args) operands.push_back(&a);
    run_kernel(op, operands, services ? *services : local);
    return r.floats;
}

void expect_triple(const std::vector<float>& got, float x, float y, float z, float tol = 1e-6f) {
    ASSERT_EQ(got.size(), 3u);
    EXPECT_NEAR(got[0], x, tol);
    EXPECT_NEAR(got[1], y, tol);
    EXPECT_NEAR(got[2], z, tol);
}

std::vector<float> translation(float x, float y, float z) {
    return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, y, z, 1};
}

TEST(GeometryComponents, ReadAndWrite) {
    EXPECT_EQ(eval("xcomp", kF, {u(kP, {1, 2, 3})})[0], 1.f);
    EXPECT_EQ(eval("ycomp", kF, {u(kV, {1, 2, 3})})[0], 2.f);
    EXPECT_EQ(eval("zcomp", kF, {u(kN, {1, 2, 3})})[0], 3.f);
    // Masked, with a uniform value into a varying point: only active points change.
    TestServices s;
    TestArg p = TestArg::varying_points(kP, {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
    TestArg y = u(kF, {-1});
    std::vector<uint8_t> mask{1, 0, 1};
    run_kernel("setycomp", {&p, &y}, s, 3, &mask);
    EXPECT_EQ(p.get(1, 0), -1.f);
    EXPECT_EQ(p.get(1, 1), 5.f);
    EXPECT_EQ(p.get(1, 2), -1.f);
    EXPECT_EQ(p.get(0, 2), 7.f);
    EXPECT_EQ(p.get(2, 2), 9.f);
}

TEST(GeometryLength, KnownValuesAndExtremes) {
    EXPECT_FLOAT_EQ(eval("length", kF, {u(kV, {3, 4, 12})})[0], 13.f);
    EXPECT_EQ(eval("length", kF, {u(kV, {0, 0, 0})})[0], 0.f);
    // The squares would overflow (1e60) and underflow (1e-60) in float.
    EXPECT_FLOAT_EQ(eval("length", kF, {u(kV, {3e30f, 4e30f, 0})})[0], 5e30f);
    EXPECT_FLOAT_EQ(eval("length", kF, {u(kV, {3e-30f, 4e-30f, 0})})[0], 5e-30f);
    EXPECT_TRUE(std::isnan(eval("length", kF, {u(kV, {kNaN, 0, 0})})[0]));
    EXPECT_FLOAT_EQ(eval("distance", kF, {u(kP, {1, 1, 1}), u(kP, {4, 5, 1})})[0], 5.f);
}

TEST(GeometryNormalize, UnitZeroHugeTiny) {
    expect_triple(eval("normalize", kV, {u(kV, {3, 0, 4})}), 0.6f, 0, 0.8f);
    expect_triple(eval("normalize", kV, {u(kV, {0, 0, 0})}), 0, 0, 0);
    expect_triple(eval("normalize", kN, {u(kN, {3e30f, 0, 4e30f})}), 0.6f, 0, 0.8f);
    expect_triple(eval("normalize", kP, {u(kP, {3e-30f, 0, 4e-30f})}), 0.6f, 0, 0.8f);
    expect_triple(eval("normalize", kV, {u(kV, {1e-45f, 0, 0})}), 1, 0, 0);  // a denormal
}

TEST(GeometryNormalize, MaskedVaryingLeavesInactiveLanes) {
    TestServices s;
    TestArg v = TestArg::varying_points(kV, {{2, 0, 0}, {0, 3, 0}, {0, 0, 4}});
    TestArg r = TestArg::varying_points(kV, {{9, 9, 9}, {9, 9, 9}, {9, 9, 9}});
    std::vector<uint8_t> mask{0, 1, 0};
    run_kernel("normalize", {&r, &v}, s, 3, &mask);
    EXPECT_EQ(r.get(0, 0), 9.f);
    EXPECT_EQ(r.get(1, 1), 1.f);
    EXPECT_EQ(r.get(2, 2), 9.f);
}

TEST(GeometryPtlined, SegmentEndsAndBeyond) {
    auto d = [](std::vector<float> q) { return eval("ptlined", kF, {u(kP, {0, 0, 0}), u(kP, {2, 0, 0}), u(kP, q)})[0]; };
    EXPECT_FLOAT_EQ(d({1, 1, 0}), 1.f);    // over the middle
    EXPECT_FLOAT_EQ(d({0, 0, 0}), 0.f);    // at P0
    EXPECT_FLOAT_EQ(d({2, 0, 0}), 0.f);    // at P1
    EXPECT_FLOAT_EQ(d({-3, 4, 0}), 5.f);   // beyond P0: distance to P0
    EXPECT_FLOAT_EQ(d({5, 0, 4}), 5.f);    // beyond P1: distance to P1
    // A segment that is a point.
    EXPECT_FLOAT_EQ(eval("ptlined", kF, {u(kP, {1, 1, 1}), u(kP, {1, 1, 1}), u(kP, {1, 4, 5})})[0], 5.f);
}

TEST(GeometryPtlined, MixedUniformAndVarying) {
    TestServices s;
    TestArg p0 = u(kP, {0, 0, 0}), p1 = u(kP, {2, 0, 0});
    TestArg q = TestArg::varying_points(kP, {{1, 3, 0}, {-1, 0, 0}, {3, 0, 0}});
    TestArg r = TestArg::result(kF, true, 3);
    run_kernel("ptlined", {&r, &p0, &p1, &q}, s, 3);
    EXPECT_FLOAT_EQ(r.get(0, 0), 3.f);
    EXPECT_FLOAT_EQ(r.get(0, 1), 1.f);
    EXPECT_FLOAT_EQ(r.get(0, 2), 1.f);
}

TEST(GeometryRotate, PointsAboutAnAxisLine) {
    // Right-hand rule about +z: x goes to y.
    expect_triple(eval("rotate", kP, {u(kP, {1, 0, 0}), u(kF, {kPi / 2}), u(kP, {0, 0, 0}), u(kP, {0, 0, 1})}), 0, 1, 0);
    // Half a turn about the vertical line through (1, 1, *).
    expect_triple(eval("rotate", kP, {u(kP, {2, 1, 5}), u(kF, {kPi}), u(kP, {1, 1, 0}), u(kP, {1, 1, 3})}), 0, 1, 5,
                  1e-5f);
    // The axis's direction sets the sense: about -z, x goes to -y.
    expect_triple(eval("rotate", kP, {u(kP, {1, 0, 0}), u(kF, {kPi / 2}), u(kP, {0, 0, 1}), u(kP, {0, 0, 0})}), 0, -1, 0);
    // A vector ignores where the axis is.
    expect_triple(eval("rotate", kV, {u(kV, {1, 0, 0}), u(kF, {kPi / 2}), u(kP, {5, 5, 0}), u(kP, {5, 5, 1})}), 0, 1, 0);
    // A zero-length axis leaves Q as it is.
    expect_triple(eval("rotate", kN, {u(kN, {1, 2, 3}), u(kF, {1}), u(kP, {1, 1, 1}), u(kP, {1, 1, 1})}), 1, 2, 3);
}

TEST(GeometryFaceforward, ThreeArguments) {
    auto ff = [](std::vector<float> n, std::vector<float> i, std::vector<float> ref) {
        return eval("faceforward", kV, {u(kV, n), u(kV, i), u(kV, ref)});
    };
    expect_triple(ff({0, 0, 1}, {0, 0, 1}, {0, 0, 1}), 0, 0, -1);  // I along Nref: flipped
    expect_triple(ff({0, 0, 1}, {0, 0, -1}, {0, 0, 1}), 0, 0, 1);
    expect_triple(ff({0, 0, 1}, {0, 0, 0}, {0, 0, 1}), 0, 0, 1);  // zero I: unchanged
    expect_triple(ff({0, 0, 1}, {1, 0, 0}, {0, 0, 1}), 0, 0, 1);  // I.Nref == 0: unchanged
    expect_triple(ff({0, 0, 0}, {0, 0, 1}, {0, 0, 1}), 0, 0, 0);  // zero N stays zero
}

TEST(GeometryFaceforward, TwoArgumentsUseNgOrN) {
    TestServices s;
    TestArg ng = TestArg::varying_points(kN, {{0, 0, 1}, {0, 0, -1}});
    s.globals["Ng"] = ng.view();
    TestArg n = u(kN, {0, 1, 0}), i = u(kV, {0, 0, 1});
    TestArg r = TestArg::result(kN, true, 2);
    run_kernel("faceforward", {&r, &n, &i}, s, 2);
    EXPECT_EQ(r.get(1, 0), -1.f);
    EXPECT_EQ(r.get(1, 1), 1.f);
    // No Ng bound: N is its own reference, so N faces against I.
    TestServices bare;
    expect_triple(eval("faceforward", kN, {u(kN, {0, 0, 2}), u(kV, {0, 0, 1})}, &bare), 0, 0, -2);
}

TEST(GeometryReflectRefract, KnownDirections) {
    expect_triple(eval("reflect", kV, {u(kV, {1, -1, 0}), u(kV, {0, 1, 0})}), 1, 1, 0);
    // Snell: sin(t) = eta * sin(30 deg) = 1/3 for eta = 1/1.5.
    float s30 = 0.5f, c30 = std::sqrt(3.f) / 2;
    expect_triple(eval("refract", kV, {u(kV, {s30, -c30, 0}), u(kV, {0, 1, 0}), u(kF, {1 / 1.5f})}), 1 / 3.f,
                  -std::sqrt(8.f / 9), 0);
    // eta = 1 passes straight through.
    expect_triple(eval("refract", kV, {u(kV, {s30, -c30, 0}), u(kV, {0, 1, 0}), u(kF, {1})}), s30, -c30, 0);
    // Total internal reflection at 45 degrees from glass: eta^2 (1 - cos^2) = 1.125 > 1.
    float h = std::sqrt(0.5f);
    expect_triple(eval("refract", kV, {u(kV, {h, -h, 0}), u(kV, {0, 1, 0}), u(kF, {1.5f})}), 0, 0, 0);
    // A huge eta at normal incidence stays finite.
    auto huge = eval("refract", kV, {u(kV, {0, -1, 0}), u(kV, {0, 1, 0}), u(kF, {1e30f})});
    for (float c : huge) EXPECT_TRUE(std::isfinite(c));
}

// fresnel's outputs for uniform I, N, eta: Kr, Kt, R, T.
struct FresnelOut {
    float kr, kt;
    std::vector<float> r, t;
};
FresnelOut fresnel(std::vector<float> i, std::vector<float> n, float eta) {
    TestServices s;
    TestArg ia = u(kV, i), na = u(kV, n), e = u(kF, {eta});
    TestArg kr = TestArg::result(kF, false, 1), kt = kr, kr2 = kr, kt2 = kr;
    TestArg r = TestArg::result(kV, false, 1), t = r;
    run_kernel("fresnel", {&ia, &na, &e, &kr, &kt, &r, &t}, s);
    run_kernel("fresnel", {&ia, &na, &e, &kr2, &kt2}, s);
    auto same = [](float a, float b) { return a == b || (std::isnan(a) && std::isnan(b)); };
    EXPECT_TRUE(same(kr.floats[0], kr2.floats[0]));  // both forms agree
    EXPECT_TRUE(same(kt.floats[0], kt2.floats[0]));
    return {kr.floats[0], kt.floats[0], r.floats, t.floats};
}

TEST(GeometryFresnel, NormalIncidenceObliqueAndTir) {
    for (float eta : {1 / 1.5f, 1.5f}) {
        FresnelOut f = fresnel({0, 0, -1}, {0, 0, 1}, eta);
        float r0 = (eta - 1) / (eta + 1);
        EXPECT_NEAR(f.kr, r0 * r0, 1e-7f);
        EXPECT_NEAR(f.kt, 1 - r0 * r0, 1e-7f);
    }
    // 45 degrees into glass; reference from the s/p formulas in double with Python.
    float h = std::sqrt(0.5f);
    FresnelOut f = fresnel({h, -h, 0}, {0, 1, 0}, 1 / 1.5f);
    EXPECT_NEAR(f.kr, 0.050239911f, 1e-6f);
    EXPECT_FLOAT_EQ(f.kr + f.kt, 1.f);
    expect_triple(f.r, h, h, 0);
    // Total internal reflection.
    f = fresnel({h, -h, 0}, {0, 1, 0}, 1.5f);
    EXPECT_EQ(f.kr, 1.f);
    EXPECT_EQ(f.kt, 0.f);
    expect_triple(f.t, 0, 0, 0);
    // eta = 1: nothing reflects.
    EXPECT_NEAR(fresnel({h, -h, 0}, {0, 1, 0}, 1).kr, 0.f, 1e-7f);
    // Degenerate: zero vectors (grazing), eta = 0, NaN.
    f = fresnel({0, 0, 0}, {0, 0, 0}, 0.f);
    EXPECT_EQ(f.kr, 1.f);
    EXPECT_EQ(f.kt, 0.f);
    EXPECT_EQ(fresnel({0, 0, 0}, {0, 1, 0}, 1 / 1.5f).kr, 1.f);
    EXPECT_TRUE(std::isnan(fresnel({0, -1, 0}, {0, 1, 0}, kNaN).kr));
}

TEST(GeometryTransform, MatrixForms) {
    TestArg t = u(kM, translation(1, 2, 3));
    expect_triple(eval("transform", kP, {t, u(kP, {1, 1, 1})}), 2, 3, 4);
    expect_triple(eval("vtransform", kV, {t, u(kV, {1, 1, 1})}), 1, 1, 1);
    TestArg sc = u(kM, {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
    expect_triple(eval("transform", kP, {sc, u(kP, {1, 1, 1})}), 2, 1, 1);
    // Normals by the inverse transpose: a stretch along x shortens x normals.
    expect_triple(eval("ntransform", kN, {sc, u(kN, {1, 1, 0})}), 0.5f, 1, 0);
    // A shear's normal stays perpendicular to the sheared tangent.
    TestArg shear = u(kM, {1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});  // (x, y, z) -> (x + y, y, z)
    auto n = eval("ntransform", kN, {shear, u(kN, {0, 1, 0})});
    auto tangent = eval("vtransform", kV, {shear, u(kV, {1, 0, 0})});
    EXPECT_NEAR(n[0] * tangent[0] + n[1] * tangent[1] + n[2] * tangent[2], 0.f, 1e-7f);
    // Homogeneous divide: w = z.
    TestArg persp = u(kM, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0});
    expect_triple(eval("transform", kP, {persp, u(kP, {2, 4, 2})}), 1, 2, 1);
    // w = 0: no divide.
    expect_triple(eval("transform", kP, {persp, u(kP, {2, 4, 0})}), 2, 4, 0);
    // A singular matrix leaves normals unchanged.
    TestArg zero = u(kM, std::vector<float>(16, 0.f));
    expect_triple(eval("ntransform", kN, {zero, u(kN, {1, 2, 3})}), 1, 2, 3);
}

TEST(GeometryTransform, VaryingMatrix) {
    TestServices s;
    TestArg m = TestArg::varying_points(kM, {translation(1, 0, 0), translation(0, 5, 0)});
    TestArg p = u(kP, {1, 1, 1});
    TestArg r = TestArg::result(kP, true, 2);
    run_kernel("transform", {&r, &m, &p}, s, 2);
    EXPECT_EQ(r.get(0, 0), 2.f);
    EXPECT_EQ(r.get(1, 1), 6.f);
    TestArg from = str("world");
    s.spaces[{"world", "current"}] = translation(0, 0, 10);
    run_kernel("transform", {&r, &from, &m, &p}, s, 2);
    EXPECT_EQ(r.get(2, 0), 11.f);
    EXPECT_EQ(r.get(1, 1), 6.f);
}

TEST(GeometryTransform, NamedSpacesAndErrors) {
    TestServices s;
    s.spaces[{"current", "world"}] = translation(1, 2, 3);
    s.spaces[{"world", "current"}] = translation(-1, -2, -3);
    expect_triple(eval("transform", kP, {str("world"), u(kP, {0, 0, 0})}, &s), 1, 2, 3);
    expect_triple(eval("transform", kP, {str("world"), str("current"), u(kP, {1, 2, 3})}, &s), 0, 0, 0);
    expect_triple(eval("vtransform", kV, {str("world"), u(kV, {1, 1, 1})}, &s), 1, 1, 1);
    expect_triple(eval("ntransform", kN, {str("current"), str("world"), u(kN, {0, 0, 1})}, &s), 0, 0, 1);
    // From "world" then by m: (0,0,0) -> (-1,-2,-3) -> + (1,0,0).
    expect_triple(eval("transform", kP, {str("world"), u(kM, translation(1, 0, 0)), u(kP, {0, 0, 0})}, &s), 0, -2, -3);
    // Unknown names: an error naming the space, the input unchanged.
    expect_triple(eval("transform", kP, {str("nowhere"), u(kP, {1, 2, 3})}, &s), 1, 2, 3);
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_NE(s.errors[0].find("\"nowhere\""), std::string::npos);
    expect_triple(eval("ntransform", kN, {str("nowhere"), str("world"), u(kN, {1, 2, 3})}, &s), 1, 2, 3);
    EXPECT_NE(s.errors.back().find("\"nowhere\""), std::string::npos);
    expect_triple(eval("vtransform", kV, {str("world"), str("nowhere"), u(kV, {1, 2, 3})}, &s), 1, 2, 3);
    EXPECT_NE(s.errors.back().find("\"nowhere\""), std::string::npos);
}

TEST(GeometryTransform, VaryingSpaceNamesGroupPoints) {
    TestServices s;
    s.spaces[{"current", "world"}] = translation(1, 0, 0);
    TestArg to{kS, true, 3, {}, {intern("world"), intern("bogus"), intern("world")}};
    TestArg p = TestArg::varying_points(kP, {{0, 0, 0}, {5, 5, 5}, {1, 1, 1}});
    TestArg r = TestArg::varying_points(kP, {{9, 9, 9}, {9, 9, 9}, {9, 9, 9}});
    run_kernel("transform", {&r, &to, &p}, s, 3);
    EXPECT_EQ(r.get(0, 0), 1.f);
    EXPECT_EQ(r.get(0, 1), 5.f);  // unknown: unchanged
    EXPECT_EQ(r.get(0, 2), 2.f);
    EXPECT_EQ(s.errors.size(), 1u);
}

TEST(GeometryDepth, NearFarAndDegenerate) {
    TestServices s;
    s.near_plane = 1, s.far_plane = 11;
    EXPECT_FLOAT_EQ(eval("depth", kF, {u(kP, {3, 4, 6})}, &s)[0], 0.5f);
    EXPECT_FLOAT_EQ(eval("depth", kF, {u(kP, {0, 0, 1})}, &s)[0], 0.f);
    EXPECT_FLOAT_EQ(eval("depth", kF, {u(kP, {0, 0, 11})}, &s)[0], 1.f);
    s.far_plane = 1;
    EXPECT_EQ(eval("depth", kF, {u(kP, {0, 0, 5})}, &s)[0], 0.f);
}

// --- matrix_math ---

TEST(GeometryMatrixMath, InverseTimesMatrixIsIdentity) {
    const float m[16] = {2, 0, 1, 0, 1, 3, 0, 0, 0, 1, 4, 0, 1, 2, 3, 1};
    // numpy.linalg.det and numpy.linalg.inv of m.
    EXPECT_FLOAT_EQ(matrix_math::determinant(m), 25.f);
    const float expected[16] = {0.48f, 0.04f, -0.12f, 0, -0.16f, 0.32f, 0.04f, 0, 0.04f, -0.08f, 0.24f, 0,
                                -0.28f, -0.44f, -0.68f, 1};
    float inv[16], prod[16];
    ASSERT_TRUE(matrix_math::inverse(m, inv));
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(inv[k], expected[k], 1e-7f) << k;
    matrix_math::multiply(inv, m, prod);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(prod[k], k % 5 == 0 ? 1.f : 0.f, 1e-6f) << k;
    // Round trip of a point.
    float p[3] = {0.3f, -2, 7}, q[3];
    matrix_math::transform_point(m, p, q);
    matrix_math::transform_point(inv, q, q);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(q[c], p[c], 1e-5f);
}

TEST(GeometryMatrixMath, SingularAndUnrepresentable) {
    float out[16];
    const float singular[16] = {1, 2, 3, 4, 2, 4, 6, 8, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_EQ(matrix_math::determinant(singular), 0.f);
    EXPECT_FALSE(matrix_math::inverse(singular, out));
    for (int k = 0; k < 16; ++k) EXPECT_EQ(out[k], k % 5 == 0 ? 1.f : 0.f);
    // 1e-30 * I: its determinant underflows float but the inverse (1e30 * I) is fine.
    float tiny[16] = {}, huge[16] = {};
    for (int k = 0; k < 16; k += 5) tiny[k] = 1e-30f, huge[k] = 1e-39f;
    ASSERT_TRUE(matrix_math::inverse(tiny, out));
    EXPECT_FLOAT_EQ(out[0], 1e30f);
    EXPECT_FALSE(matrix_math::inverse(huge, out));  // 1e39 overflows float
    float nan[16] = {kNaN};
    EXPECT_FALSE(matrix_math::inverse(nan, out));
}

// --- Colour ---

const TypeDesc kC(BaseType::Color);

TEST(GeometryColorComp, ReadWriteAndRange) {
    EXPECT_EQ(eval("comp", kF, {u(kC, {0.1f, 0.2f, 0.3f}), u(kF, {1})})[0], 0.2f);
    EXPECT_EQ(eval("comp", kF, {u(kC, {0.1f, 0.2f, 0.3f}), u(kF, {2.5f})})[0], 0.3f);  // rounded down
    TestServices s;
    EXPECT_EQ(eval("comp", kF, {u(kC, {0.1f, 0.2f, 0.3f}), u(kF, {3})}, &s)[0], 0.f);
    EXPECT_EQ(eval("comp", kF, {u(kC, {0.1f, 0.2f, 0.3f}), u(kF, {-0.5f})}, &s)[0], 0.f);
    EXPECT_EQ(eval("comp", kF, {u(kC, {0.1f, 0.2f, 0.3f}), u(kF, {kNaN})}, &s)[0], 0.f);
    ASSERT_EQ(s.errors.size(), 3u);
    EXPECT_NE(s.errors[0].find("index 3 is out of range 0..2"), std::string::npos);

    // setcomp with a varying index under a mask: out-of-range and inactive points keep their values.
    TestArg c = TestArg::varying_points(kC, {{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
    TestArg index = TestArg::varying_floats({0, 2, 7, 1});
    TestArg value = u(kF, {5});
    std::vector<uint8_t> mask{1, 1, 1, 0};
    TestServices s2;
    run_kernel("setcomp", {&c, &index, &value}, s2, 4, &mask);
    EXPECT_EQ(c.get(0, 0), 5.f);
    EXPECT_EQ(c.get(1, 0), 1.f);
    EXPECT_EQ(c.get(2, 1), 5.f);
    EXPECT_EQ(c.get(0, 2), 1.f);
    EXPECT_EQ(c.get(1, 2), 1.f);
    EXPECT_EQ(c.get(1, 3), 1.f);  // inactive
    EXPECT_EQ(s2.errors.size(), 1u);
}

std::vector<float> to_space(const char* space, std::vector<float> rgb, TestServices* s = nullptr) {
    return eval("ctransform", kC, {str(space), u(kC, std::move(rgb))}, s);
}

TEST(GeometryCtransform, KnownColours) {
    // hsv and hsl against Python's colorsys (rgb_to_hsv, rgb_to_hls) for (0.2, 0.4, 0.6).
    expect_triple(to_space("hsv", {0.2f, 0.4f, 0.6f}), 0.5833333f, 0.6666667f, 0.6f);
    expect_triple(to_space("hsl", {0.2f, 0.4f, 0.6f}), 0.5833333f, 0.5f, 0.4f);
    expect_triple(to_space("hsv", {0.9f, 0.3f, 0.5f}), 0.9444444f, 0.6666667f, 0.9f);
    expect_triple(to_space("hsl", {0.9f, 0.3f, 0.5f}), 0.9444444f, 0.75f, 0.6f);
    expect_triple(to_space("hsv", {1, 0, 0}), 0, 1, 1);
    expect_triple(to_space("hsv", {0, 1, 0}), 1 / 3.f, 1, 1);
    expect_triple(to_space("hsl", {1, 1, 1}), 0, 0, 1);
    expect_triple(to_space("hsv", {0, 0, 0}), 0, 0, 0);
    // CIE XYZ: the published sRGB primaries' columns (IEC 61966-2-1) and the D65 white.
    expect_triple(to_space("XYZ", {1, 0, 0}), 0.4124f, 0.2126f, 0.0193f, 1e-4f);
    expect_triple(to_space("xyz", {1, 1, 1}), 0.95046f, 1.f, 1.08906f, 1e-4f);
    // xyY of white is D65's chromaticity; black gets it too.
    expect_triple(to_space("xyY", {1, 1, 1}), 0.3127f, 0.3290f, 1.f, 1e-5f);
    expect_triple(to_space("XYY", {0, 0, 0}), 0.3127f, 0.3290f, 0.f, 1e-6f);
    // (0.2, 0.4, 0.6) by numpy: XYZ = M @ rgb, then x = X / (X + Y + Z), y likewise.
    expect_triple(to_space("xyY", {0.2f, 0.4f, 0.6f}), 0.25143628f, 0.28014299f, 0.37191066f, 1e-6f);
    // YIQ by numpy with the FCC matrix; white has no chroma.
    expect_triple(to_space("YIQ", {0.2f, 0.4f, 0.6f}), 0.363f, -0.18344f, 0.01994f, 1e-6f);
    expect_triple(to_space("yiq", {1, 1, 1}), 1, 0, 0, 1e-6f);
    expect_triple(to_space("RGB", {0.2f, 0.4f, 0.6f}), 0.2f, 0.4f, 0.6f, 0);
}

TEST(GeometryCtransform, RoundTripsAndErrors) {
    const std::vector<float> c = {0.7f, 0.2f, 0.45f};
    for (const char* space : {"rgb", "hsv", "hsl", "XYZ", "xyY", "YIQ"}) {
        auto there = to_space(space, c);
        auto back = eval("ctransform", kC, {str(space), str("rgb"), u(kC, there)});
        expect_triple(back, c[0], c[1], c[2], 2e-6f);
        // The from-to form converts through rgb.
        auto direct = eval("ctransform", kC, {str("hsv"), str(space), u(kC, to_space("hsv", c))});
        expect_triple(direct, there[0], there[1], there[2], 2e-6f);
    }
    // Hues wrap: 1.25 is 0.25.
    auto wrapped = eval("ctransform", kC, {str("hsv"), str("rgb"), u(kC, {1.25f, 1, 1})});
    auto plain = eval("ctransform", kC, {str("hsv"), str("rgb"), u(kC, {0.25f, 1, 1})});
    expect_triple(wrapped, plain[0], plain[1], plain[2]);
    TestServices s;
    expect_triple(to_space("cmyk", {0.1f, 0.2f, 0.3f}, &s), 0.1f, 0.2f, 0.3f, 0);
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_NE(s.errors[0].find("\"cmyk\""), std::string::npos);
    expect_triple(eval("ctransform", kC, {str("lab"), str("hsv"), u(kC, {0.1f, 0.2f, 0.3f})}, &s), 0.1f, 0.2f, 0.3f, 0);
    EXPECT_NE(s.errors.back().find("\"lab\""), std::string::npos);
}

TEST(GeometryCtransform, MatrixMathByName) {
    float out[3] = {-1, -1, -1};
    const float hsv[3] = {0.5f, 1, 1};
    ASSERT_TRUE(matrix_math::color_from_space(intern("HSV"), hsv, out));
    expect_triple({out[0], out[1], out[2]}, 0, 1, 1);
    EXPECT_FALSE(matrix_math::color_to_space(intern("nope"), hsv, out));
    expect_triple({out[0], out[1], out[2]}, 0, 1, 1);  // untouched
}

TEST(GeometryExtremes, RowsOfTheNumericsTable) {
    const float inf = std::numeric_limits<float>::infinity();
    EXPECT_EQ(eval("distance", kF, {u(kP, {3e38f, 0, 0}), u(kP, {-3e38f, 0, 0})})[0], inf);
    auto n = eval("normalize", kV, {u(kV, {inf, 1, 0})});
    EXPECT_TRUE(std::isnan(n[0]));
    EXPECT_EQ(n[1], 0.f);
    expect_triple(eval("refract", kV, {u(kV, {0, 0, 0}), u(kV, {0, 1, 0}), u(kF, {0.6f})}), 0, -0.8f, 0);
    float h = std::sqrt(0.5f);
    EXPECT_EQ(fresnel({h, -h, 0}, {0, 1, 0}, -1 / 1.5f).kr, fresnel({h, -h, 0}, {0, 1, 0}, 1 / 1.5f).kr);
    expect_triple(to_space("hsl", {1.5f, 0.5f, 0.5f}), 0, 0, 1);  // lightness 1 with chroma
    expect_triple(eval("ctransform", kC, {str("xyY"), str("rgb"), u(kC, {0.3f, 0, 1})}), 0, 0, 0);
    expect_triple(eval("ctransform", kC, {str("hsv"), str("rgb"), u(kC, {kNaN, 1, 1})}), 1, 0, 0);
    std::vector<float> big(16, 0.f);
    for (int k = 0; k < 16; k += 5) big[size_t(k)] = 1e30f;
    EXPECT_EQ(eval("determinant", kF, {u(kM, big)})[0], inf);
    TestServices s;
    s.near_plane = 0, s.far_plane = 10;
    EXPECT_FLOAT_EQ(eval("depth", kF, {u(kP, {0, 0, 5})}, &s)[0], 0.5f);  // current == camera here
    EXPECT_TRUE(s.errors.empty());
}

// --- Matrix kernels ---

TEST(GeometryMatrixKernels, CompSetcompDeterminant) {
    std::vector<float> m(16);
    for (int k = 0; k < 16; ++k) m[size_t(k)] = float(k);
    EXPECT_EQ(eval("comp", kF, {u(kM, m), u(kF, {2}), u(kF, {3})})[0], 11.f);
    TestServices s;
    EXPECT_EQ(eval("comp", kF, {u(kM, m), u(kF, {4}), u(kF, {0})}, &s)[0], 0.f);
    EXPECT_EQ(s.errors.size(), 1u);
    TestArg ma = u(kM, m), row = u(kF, {1}), col = u(kF, {2}), value = u(kF, {-7});
    run_kernel("setcomp", {&ma, &row, &col, &value}, s);
    EXPECT_EQ(ma.floats[6], -7.f);
    TestArg bad = u(kF, {-1});
    run_kernel("setcomp", {&ma, &bad, &col, &value}, s);
    EXPECT_EQ(s.errors.size(), 2u);
    EXPECT_EQ(ma.floats, (std::vector<float>{0, 1, 2, 3, 4, 5, -7, 7, 8, 9, 10, 11, 12, 13, 14, 15}));
    // numpy.linalg.det: 25.
    EXPECT_FLOAT_EQ(eval("determinant", kF, {u(kM, {2, 0, 1, 0, 1, 3, 0, 0, 0, 1, 4, 0, 1, 2, 3, 1})})[0], 25.f);
    EXPECT_EQ(eval("determinant", kF, {u(kM, m)})[0], 0.f);
}

TEST(GeometryMatrixKernels, ConcatenationsActFirst) {
    std::vector<float> id = translation(0, 0, 0);
    auto apply = [](const std::vector<float>& m, std::vector<float> p) { return eval("transform", kP, {u(kM, m), u(kP, p)}); };
    auto t = eval("translate", kM, {u(kM, id), u(kV, {1, 2, 3})});
    expect_triple(apply(t, {1, 1, 1}), 2, 3, 4);
    auto r = eval("rotate", kM, {u(kM, id), u(kF, {kPi / 2}), u(kV, {0, 0, 2})});
    expect_triple(apply(r, {1, 0, 0}), 0, 1, 0);
    auto sc = eval("scale", kM, {u(kM, id), u(kP, {2, 3, 4})});
    expect_triple(apply(sc, {1, 1, 1}), 2, 3, 4);
    // rotate(translate(1, t), ...): the rotation acts first, then the translation.
    auto tr = eval("rotate", kM, {u(kM, t), u(kF, {kPi / 2}), u(kV, {0, 0, 1})});
    expect_triple(apply(tr, {1, 0, 0}), 1, 3, 3);
    // A zero axis leaves the matrix as it is.
    EXPECT_EQ(eval("rotate", kM, {u(kM, t), u(kF, {1}), u(kV, {0, 0, 0})}), t);
}

TEST(GeometryMatrixKernels, VaryingMatrixWithUniformVector) {
    TestServices s;
    TestArg m = TestArg::varying_points(kM, {translation(0, 0, 0), translation(1, 1, 1)});
    TestArg v = u(kV, {1, 0, 0});
    TestArg r = TestArg::result(kM, true, 2);
    std::vector<uint8_t> mask{0, 1};
    run_kernel("translate", {&r, &m, &v}, s, 2, &mask);
    EXPECT_EQ(r.get(12, 0), 0.f);  // inactive: untouched (zero)
    EXPECT_EQ(r.get(12, 1), 2.f);
    EXPECT_EQ(r.get(13, 1), 1.f);
    EXPECT_EQ(r.get(15, 1), 1.f);
}

}  // namespace
}  // namespace sheen

namespace sheen::testing {
namespace {

// normalize works in float (docs/numerics/geometry.md): within 3 ULP of the
// unit vector computed in double, over components from 1e-30 to 1e30.
TEST(GeometryNormalize, WithinThreeUlpOfDoubleAcrossMagnitudes) {
    auto ordered = [](float f) {
        int32_t i;
        std::memcpy(&i, &f, sizeof i);
        return i < 0 ? -int64_t(i & 0x7fffffff) : int64_t(i);
    };
    uint32_t state = 12345;
    auto next = [&] {
        state = state * 1664525u + 1013904223u;
        return float(state >> 8) / 16777216.f;
    };
    const int n = 1 << 14;
    std::vector<std::vector<float>> points(n);
    for (auto& p : points) {
        float scale = std::pow(10.f, 60.f * next() - 30.f);
        p = {(2 * next() - 1) * scale, (2 * next() - 1) * scale, (2 * next() - 1) * scale};
    }
    TestArg a = TestArg::varying_points(TypeDesc(BaseType::Vector), points);
    TestArg r = TestArg::result(TypeDesc(BaseType::Vector), true, n);
    TestServices sv;
    run_kernel("normalize", {&r, &a}, sv, n);
    int64_t worst = 0;
    for (int i = 0; i < n; ++i) {
        double x = points[size_t(i)][0], y = points[size_t(i)][1], z = points[size_t(i)][2];
        double len = std::sqrt(x * x + y * y + z * z);
        for (int c = 0; c < 3; ++c) {
            float want = float(points[size_t(i)][size_t(c)] / len);
            worst = std::max<int64_t>(worst, std::llabs(ordered(r.get(c, i)) - ordered(want)));
        }
    }
    EXPECT_LE(worst, 3);
}

}  // namespace
}  // namespace sheen::testing
