// Tests of noise, pnoise, cellnoise and random (kernels_noise.cpp); the
// numbers they check are documented in docs/numerics/noise.md.
#include "kernel_testing.h"
#include "registry.h"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace sheen {
namespace {

using testing::run_kernel;
using testing::TestArg;
using testing::TestServices;

using Coords = std::vector<std::array<float, 4>>;  // per point; the first D are used

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::nanf("");
// "A few ULP" of a noise value: ulp(0.5) is 6e-8.
constexpr double kFewUlp = 2.5e-7;

// One operand of a call: components first..first+comps-1 of every point.
TestArg operand(BaseType type, const Coords& pts, int first, int comps, bool varying) {
    int n = varying ? int(pts.size()) : 1;
    TestArg a{TypeDesc(type), varying, n, {}, {}};
    for (int c = 0; c < comps; ++c)
        for (int i = 0; i < n; ++i) a.floats.push_back(pts[size_t(i)][size_t(first + c)]);
    return a;
}

// The operands of a D-dimensional call: (float v), (float u, float v),
// (point pt) or (point pt, float t). pnoise's periods have the same shape.
std::vector<TestArg> shape(int D, const Coords& pts, bool varying) {
    switch (D) {
    case 1: return {operand(BaseType::Float, pts, 0, 1, varying)};
    case 2: return {operand(BaseType::Float, pts, 0, 1, varying), operand(BaseType::Float, pts, 1, 1, varying)};
    case 3: return {operand(BaseType::Point, pts, 0, 3, varying)};
    default: return {operand(BaseType::Point, pts, 0, 3, varying), operand(BaseType::Float, pts, 3, 1, varying)};
    }
}

struct Call {
    std::string op;  // noise, pnoise or cellnoise
    BaseType result = BaseType::Float;
    int dims = 3;
    std::array<float, 4> periods = {};  // pnoise only
    bool varying = true;
};

// Runs a call over the points (uniform operands, and a uniform result, when
// !call.varying: then only pts[0] counts). Inactive lanes keep `fill`.
TestArg run(const Call& call, const Coords& pts, const std::vector<uint8_t>* mask = nullptr, float fill = 0.f) {
    int n = call.varying ? int(pts.size()) : 1;
    TestArg result = TestArg::result(TypeDesc(call.result), call.varying, n);
    std::fill(result.floats.begin(), result.floats.end(), fill);
    std::vector<TestArg> coords = shape(call.dims, pts, call.varying);
    std::vector<TestArg> periods = call.op == "pnoise" ? shape(call.dims, {call.periods}, false) : std::vector<TestArg>{};
    std::vector<TestArg*> ops = {&result};
    for (TestArg& a : coords) ops.push_back(&a);
    for (TestArg& a : periods) ops.push_back(&a);
    TestServices services;
    run_kernel(call.op, ops, services, n, mask);
    return result;
}

// The first component of a float call at one point.
float at(const Call& call, std::array<float, 4> p) { return run(call, {p}).get(0); }

Coords random_points(size_t n, float lo, float hi, uint32_t seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(lo, hi);
    Coords pts(n);
    for (auto& p : pts) p = {u(rng), u(rng), u(rng), u(rng)};
    return pts;
}

Call noise(int dims, BaseType result = BaseType::Float) { return {"noise", result, dims}; }
Call cellnoise(int dims, BaseType result = BaseType::Float) { return {"cellnoise", result, dims}; }
Call pnoise(int dims, std::array<float, 4> periods, BaseType result = BaseType::Float) {
    return {"pnoise", result, dims, periods};
}

// --- Known values ---

// From an independent double-precision transcription of the algorithm in
// Python (exact integer hashing; the script is in docs/numerics/noise.md),
// fed the float nearest each coordinate; pnoise with periods (3, 5, 2, 7).
struct Known {
    int dims;
    std::array<float, 4> x;
    double noise[3], pnoise[3], cell[3];
};
const Known kKnown[] = {
    {1, {0.3f}, {0.635948488, 0.621999877, 0.420715159}, {0.635948488, 0.621999877, 0.420715159}, {0.951627076, 0.975306749, 0.24182266}},
    {1, {-2.71f}, {0.260384048, 0.286268119, 0.71765137}, {0.633357613, 0.619745718, 0.423038583}, {0.626466453, 0.245242298, 0.179869413}},
    {1, {17.125f}, {0.466191714, 0.422948847, 0.56520639}, {0.528859204, 0.45461584, 0.426153292}, {0.973372877, 0.980971098, 0.371922612}},
    {1, {1234.5678f}, {0.57048783, 0.783680974, 0.373505765}, {0.416343451, 0.584185906, 0.703524015}, {0.621665478, 0.0922028422, 0.297900975}},
    {2, {0.3f, 0.7f}, {0.557905652, 0.648277078, 0.784383772}, {0.557905652, 0.648277078, 0.784383772}, {0.951627076, 0.921218693, 0.282010376}},
    {2, {-2.71f, 5.5f}, {0.328091737, 0.466319389, 0.555138758}, {0.666175171, 0.680981533, 0.800554696}, {0.57887435, 0.30160886, 0.204233885}},
    {2, {17.125f, -0.0625f}, {0.585318769, 0.549714539, 0.462957811}, {0.401888747, 0.541255589, 0.401578978}, {0.972299337, 0.600943387, 0.280730963}},
    {2, {1234.5678f, -99.01f}, {0.6088706, 0.530120883, 0.459179565}, {0.364338207, 0.481695931, 0.211340193}, {0.0924575925, 0.207396865, 0.359835565}},
    {3, {0.3f, 0.7f, 0.1f}, {0.581700448, 0.720948616, 0.415012264}, {0.581700448, 0.720948616, 0.415012264}, {0.951627076, 0.215801537, 0.747543871}},
    {3, {-2.71f, 5.5f, 3.25f}, {0.529919209, 0.56671761, 0.305247245}, {0.652954966, 0.73681799, 0.548550974}, {0.547011495, 0.917781174, 0.559379458}},
    {3, {17.125f, -0.0625f, -8.9f}, {0.474829936, 0.426045955, 0.536041598}, {0.538451061, 0.383786334, 0.425136482}, {0.823756754, 0.883980513, 0.870046198}},
    {3, {1234.5678f, -99.01f, 42.42f}, {0.455054391, 0.35480811, 0.392372688}, {0.214673446, 0.433139159, 0.576276261}, {0.354242861, 0.493997753, 0.935879648}},
    {4, {0.3f, 0.7f, 0.1f, 0.9f}, {0.46132574, 0.708444981, 0.537376147}, {0.46132574, 0.708444981, 0.537376147}, {0.951627076, 0.289899647, 0.616271496}},
    {4, {-2.71f, 5.5f, 3.25f, -1.5f}, {0.467814908, 0.364317144, 0.558464271}, {0.417536965, 0.586589479, 0.492041134}, {0.122665644, 0.497274339, 0.396657825}},
    {4, {17.125f, -0.0625f, -8.9f, 6.6f}, {0.462140746, 0.311996469, 0.4400413}, {0.564249575, 0.471386334, 0.48423005}, {0.561424911, 0.962918222, 0.962920845}},
    {4, {1234.5678f, -99.01f, 42.42f, -7.77f}, {0.598163144, 0.460718164, 0.716729242}, {0.274909459, 0.605839675, 0.573289597}, {0.349286079, 0.955662549, 0.3679896}},
};

TEST(NoiseKernels, MatchReferenceValues) {
    for (const Known& k : kKnown) {
        for (int c = 0; c < 3; ++c) {
            SCOPED_TRACE(::testing::Message() << "dims " << k.dims << " x " << k.x[0] << " comp " << c);
            EXPECT_NEAR(run(noise(k.dims, BaseType::Color), {k.x}).get(c), k.noise[c], kFewUlp);
            EXPECT_NEAR(run(pnoise(k.dims, {3, 5, 2, 7}, BaseType::Color), {k.x}).get(c), k.pnoise[c], kFewUlp);
            EXPECT_EQ(run(cellnoise(k.dims, BaseType::Color), {k.x}).get(c), float(k.cell[c]));
        }
    }
}

TEST(NoiseKernels, HalfAtLatticePoints) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<int> cell(-5000, 5000);
    Coords pts = {{0, 0, 0, 0}, {1 << 20, -(1 << 22), 8388607, -8388607}};
    for (int i = 0; i < 200; ++i) pts.push_back({float(cell(rng)), float(cell(rng)), float(cell(rng)), float(cell(rng))});
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D, BaseType::Color), pnoise(D, {3, 5, 2, 7}, BaseType::Vector)}) {
            TestArg r = run(call, pts);
            for (int c = 0; c < 3; ++c)
                for (size_t i = 0; i < pts.size(); ++i) ASSERT_EQ(r.get(c, int(i)), 0.5f) << call.op << " " << D << "-D";
        }
    }
}

// --- Distribution ---

TEST(NoiseKernels, RangeMeanAndVarianceOverAMillionPoints) {
    Coords pts = random_points(1000000, -1000.f, 1000.f);
    for (int D = 1; D <= 4; ++D) {
        TestArg r = run(noise(D), pts);
        double lo = 1, hi = 0, sum = 0, squares = 0;
        for (float v : r.floats) lo = std::min(lo, double(v)), hi = std::max(hi, double(v)), sum += v, squares += double(v) * v;
        double mean = sum / double(pts.size()), sd = std::sqrt(squares / double(pts.size()) - mean * mean);
        SCOPED_TRACE(::testing::Message() << D << "-D: range " << lo << ".." << hi << " mean " << mean << " sd " << sd);
        EXPECT_GE(lo, 0.0);
        EXPECT_LE(hi, 1.0);
        EXPECT_GT(hi - lo, 0.6);  // it spreads, though it clusters around 0.5
        EXPECT_NEAR(mean, 0.5, 0.002);
        EXPECT_GT(sd, 0.08);
        EXPECT_LT(sd, 0.2);
    }
}

// Pearson's correlation of two components of a triple result.
double correlation(const TestArg& r, int a, int b) {
    int n = r.npoints;
    double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
    for (int i = 0; i < n; ++i) {
        double x = r.get(a, i), y = r.get(b, i);
        sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    }
    double cov = sab / n - sa / n * sb / n;
    return cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
}

// Over a wide domain, so that even in 1-D there are enough independent
// cells for the sample correlation to be small (its standard error is about
// 1 / sqrt(cells)).
TEST(NoiseKernels, TripleComponentsAreIndependent) {
    Coords pts = random_points(200000, -1e5f, 1e5f);
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D, BaseType::Color), pnoise(D, {65536, 65536, 65536, 65536}, BaseType::Point),
                                 cellnoise(D, BaseType::Vector)}) {
            TestArg r = run(call, pts);
            for (auto [a, b] : {std::pair{0, 1}, {0, 2}, {1, 2}})
                EXPECT_LT(std::fabs(correlation(r, a, b)), 0.02) << call.op << " " << D << "-D " << a << b;
        }
    }
}

TEST(NoiseKernels, FloatResultIsTheFirstComponentAndTriplesAgree) {
    Coords pts = random_points(300, -20.f, 20.f);
    for (int D = 1; D <= 4; ++D) {
        for (Call call : {noise(D), pnoise(D, {2, 3, 4, 5}), cellnoise(D)}) {
            TestArg f = run(call, pts);
            call.result = BaseType::Color;
            TestArg color = run(call, pts);
            for (BaseType t : {BaseType::Point, BaseType::Vector, BaseType::Normal}) {
                call.result = t;
                EXPECT_EQ(run(call, pts).floats, color.floats) << call.op;
            }
            for (size_t i = 0; i < pts.size(); ++i) ASSERT_EQ(f.get(0, int(i)), color.get(0, int(i))) << call.op;
        }
    }
}

// --- Smoothness ---

// A random unit direction in D dimensions.
std::array<float, 4> direction(std::mt19937& rng, int D) {
    std::normal_distribution<float> g;
    std::array<float, 4> d = {};
    float len = 0;
    for (int a = 0; a < D; ++a) d[size_t(a)] = g(rng), len += d[size_t(a)] * d[size_t(a)];
    for (float& v : d) v /= std::sqrt(len);
    return d;
}

Coords moved(const Coords& pts, const std::vector<std::array<float, 4>>& dirs, float h) {
    Coords out = pts;
    for (size_t i = 0; i < pts.size(); ++i)
        for (size_t a = 0; a < 4; ++a) out[i][a] += h * dirs[i][a];
    return out;
}

// The slope is below 2 per unit (measured: up to 1.3), so a step of h
// changes the value by less than 2h: no jumps, across cell faces too.
// The second difference is O(h^2), with no kinks at the faces (the fade's
// first derivative vanishes there): C1 (indeed C2). Measured: up to 6.5.
TEST(NoiseKernels, ContinuousWithBoundedSlopeAndNoKinks) {
    std::mt19937 rng(11);
    Coords pts = random_points(20000, -50.f, 50.f);
    for (size_t i = 0; i < pts.size(); i += 2)  // half the points on lattice planes, where the cells meet
        for (float& v : pts[i]) v = std::round(v);
    for (int D = 1; D <= 4; ++D) {
        std::vector<std::array<float, 4>> dirs;
        for (size_t i = 0; i < pts.size(); ++i) dirs.push_back(direction(rng, D));
        for (Call call : {noise(D), pnoise(D, {3, 3, 3, 3})}) {
            const float h = 1e-2f;
            TestArg f = run(call, pts), ahead = run(call, moved(pts, dirs, h)), behind = run(call, moved(pts, dirs, -h));
            double slope = 0, curvature = 0;
            for (size_t i = 0; i < pts.size(); ++i) {
                double f0 = f.get(0, int(i)), f1 = ahead.get(0, int(i)), fm = behind.get(0, int(i));
                slope = std::max(slope, std::fabs(f1 - f0) / h);
                curvature = std::max(curvature, std::fabs(f1 - 2 * f0 + fm) / (h * h));
            }
            EXPECT_LT(slope, 2.0) << call.op << " " << D << "-D";
            EXPECT_LT(curvature, 12.0) << call.op << " " << D << "-D";
        }
    }
}

// --- pnoise ---

TEST(PNoise, PeriodicInEveryDimension) {
    // Coordinates on a 1/256 grid: x + period is exact, so the fraction, and
    // hence the value, must repeat bit for bit.
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> k(-2048, 2048);
    Coords pts(500);
    for (auto& p : pts) p = {k(rng) / 256.f, k(rng) / 256.f, k(rng) / 256.f, k(rng) / 256.f};
    const std::array<float, 4> periods = {3, 5, 2, 7};
    for (int D = 1; D <= 4; ++D) {
        Call call = pnoise(D, periods, BaseType::Color);
        TestArg base = run(call, pts);
        for (int axis = 0; axis < D; ++axis) {
            for (float times : {1.f, -1.f, 4.f}) {
                Coords shifted = pts;
                for (auto& p : shifted) p[size_t(axis)] += times * periods[size_t(axis)];
                EXPECT_EQ(run(call, shifted).floats, base.floats) << D << "-D axis " << axis << " x" << times;
            }
        }
    }
}

TEST(PNoise, PeriodicToAFewUlpAtArbitraryFloats) {
    // x + period rounds to ulp(x + period); the value may move by slope times that.
    Coords pts = random_points(5000, -10.f, 10.f);
    for (int D = 1; D <= 4; ++D) {
        Call call = pnoise(D, {6, 6, 6, 6});
        TestArg base = run(call, pts);
        Coords shifted = pts;
        for (auto& p : shifted)
            for (float& v : p) v += 6.f;
        TestArg r = run(call, shifted);
        for (size_t i = 0; i < pts.size(); ++i) {
            double rounding = 0;
            for (int a = 0; a < D; ++a) rounding += std::fabs(double(shifted[i][size_t(a)]) - 6.0 - pts[i][size_t(a)]);
            ASSERT_NEAR(r.get(0, int(i)), base.get(0, int(i)), 2.0 * rounding + kFewUlp) << D << "-D point " << i;
        }
    }
}

TEST(PNoise, PeriodsRoundToIntegers) {
    Coords pts = random_points(300, -20.f, 20.f);
    EXPECT_EQ(run(pnoise(3, {4.6f, 2.5f, 1.4f}), pts).floats, run(pnoise(3, {5, 3, 1}), pts).floats);
    // Period 1: every lattice point has the same gradient along that axis.
    Coords shifted = pts;
    for (auto& p : shifted) p[0] += 1.f;
    for (size_t i = 0; i < pts.size(); ++i) pts[i][0] = std::round(pts[i][0] * 64.f) / 64.f, shifted[i][0] = pts[i][0] + 1.f;
    EXPECT_EQ(run(pnoise(1, {1}), shifted).floats, run(pnoise(1, {1}), pts).floats);
}

TEST(PNoise, PeriodsBelowOneOrBeyondTwoToThe23MeanNoPeriod) {
    Coords pts = random_points(300, -20.f, 20.f);
    for (int D = 1; D <= 4; ++D) {
        TestArg plain = run(noise(D, BaseType::Color), pts);
        for (float p : {0.f, -3.f, 0.4f, 1e30f, 16777216.f, kInf, -kInf, kNaN})
            EXPECT_EQ(run(pnoise(D, {p, p, p, p}, BaseType::Color), pts).floats, plain.floats) << D << "-D period " << p;
    }
    // Mixed: a period on the first axis only.
    Coords a = {{0.25f, 0.5f, 0.75f, 0}}, b = {{3.25f, 0.5f, 0.75f, 0}};
    EXPECT_EQ(run(pnoise(3, {3, 0, -1}), a).floats, run(pnoise(3, {3, 0, -1}), b).floats);
    EXPECT_NE(run(pnoise(3, {0, 0, 0}), a).floats, run(pnoise(3, {0, 0, 0}), b).floats);
}

// --- cellnoise ---

TEST(CellNoise, ConstantOnEachCellAndInZeroToOne) {
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> cell(-100000, 100000);
    for (int D = 1; D <= 4; ++D) {
        Coords corners, inside;
        for (int i = 0; i < 500; ++i) {
            std::array<float, 4> c = {float(cell(rng)), float(cell(rng)), float(cell(rng)), float(cell(rng))};
            for (float f : {0.f, 0.25f, 0.5f, 0.96875f}) {
                corners.push_back(c);
                std::array<float, 4> p = c;
                for (float& v : p) v += f;
                inside.push_back(p);
            }
        }
        TestArg a = run(cellnoise(D, BaseType::Color), corners), b = run(cellnoise(D, BaseType::Color), inside);
        EXPECT_EQ(a.floats, b.floats) << D << "-D";
        for (float v : b.floats) ASSERT_TRUE(v >= 0.f && v < 1.f) << v;
    }
    // Floor, not truncation: -0.5 is in cell -1; -0 and +0 are the same cell.
    EXPECT_EQ(at(cellnoise(1), {-0.5f}), at(cellnoise(1), {-1.f}));
    EXPECT_NE(at(cellnoise(1), {-0.5f}), at(cellnoise(1), {0.f}));
    EXPECT_EQ(at(cellnoise(1), {-0.f}), at(cellnoise(1), {0.f}));
}

// Chi-square of the values of many distinct cells over 32 equal bins: below
// the 0.1% critical value for 31 degrees of freedom.
TEST(CellNoise, UniformByChiSquare) {
    const int bins = 32;
    for (int D = 1; D <= 4; ++D) {
        Coords pts;
        for (int i = 0; i < 64000; ++i) {  // a block of neighbouring cells, the hard case for a hash
            int x = i % 40, y = (i / 40) % 40, z = i / 1600;
            pts.push_back({float(D == 1 ? i : x), float(D == 2 ? i / 40 : y), float(D == 3 ? z : z % 8), float(z / 8)});
        }
        TestArg r = run(cellnoise(D, BaseType::Color), pts);
        for (int c = 0; c < 3; ++c) {
            std::vector<double> count(bins);
            for (int i = 0; i < r.npoints; ++i) count[size_t(r.get(c, i) * bins)] += 1;
            double expected = double(r.npoints) / bins, chi2 = 0;
            for (double k : count) chi2 += (k - expected) * (k - expected) / expected;
            EXPECT_LT(chi2, 61.1) << D << "-D comp " << c;
        }
    }
}

// --- Extremes (the table in docs/numerics/noise.md) ---

TEST(NoiseKernels, ExtremeCoordinatesEverywhere) {
    const float denormal = 1e-40f;
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D, BaseType::Color), pnoise(D, {3, 5, 2, 7}, BaseType::Color)}) {
            SCOPED_TRACE(call.op + " " + std::to_string(D) + "-D");
            // Every float of magnitude 2^23 or more is an integer: a lattice point.
            for (float x : {8388608.f, -8388609.f, 16777216.f, 3e9f, 1e30f, -1e30f, kInf, -kInf, kNaN, 0.f, -0.f,
                            1e-30f, denormal, std::numeric_limits<float>::min()}) {
                TestArg r = run(call, {{x, x, x, x}});
                for (int c = 0; c < 3; ++c) EXPECT_EQ(r.get(c), 0.5f) << x;
            }
            // Just below 0 the fraction rounds to 1: the point is the lattice point 0, up to rounding.
            for (float x : {-1e-30f, -denormal}) {
                TestArg r = run(call, {{x, x, x, x}});
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.get(c), 0.5f, kFewUlp) << x;
            }
        }
    }
}

TEST(NoiseKernels, ExtremeCoordinateOnOneAxis) {
    // Huge, infinite and NaN coordinates act as a lattice plane: 2^24 with
    // their sign (NaN: 0); tiny ones as 0.
    const std::array<float, 4> p = {0.37f, 1.61f, -2.23f, 5.09f};
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D, BaseType::Color), pnoise(D, {3, 5, 2, 7}, BaseType::Color)}) {
            for (int axis = 0; axis < D; ++axis) {
                auto with = [&](float v) {
                    std::array<float, 4> q = p;
                    q[size_t(axis)] = v;
                    return run(call, {q}).floats;
                };
                SCOPED_TRACE(call.op + " " + std::to_string(D) + "-D axis " + std::to_string(axis));
                EXPECT_EQ(with(1e30f), with(16777216.f));
                EXPECT_EQ(with(kInf), with(16777216.f));
                EXPECT_EQ(with(-1e30f), with(-16777216.f));
                EXPECT_EQ(with(-kInf), with(-16777216.f));
                EXPECT_EQ(with(kNaN), with(0.f));
                EXPECT_EQ(with(1e-30f), with(0.f));
                EXPECT_EQ(with(1e-40f), with(0.f));
                std::vector<float> below = with(-1e-40f), zero = with(0.f);
                for (size_t c = 0; c < 3; ++c) EXPECT_NEAR(below[c], zero[c], kFewUlp);
            }
        }
    }
}

TEST(NoiseKernels, FractionResolutionNearTwoToThe22) {
    // At 2^22 the spacing of floats is 0.5: exactly two samples per cell,
    // the lattice point (0.5) and the cell's centre.
    float x = 4194304.f;
    EXPECT_EQ(at(noise(1), {x}), 0.5f);
    EXPECT_NE(at(noise(1), {x + 0.5f}), 0.5f);
    float v = at(noise(1), {x + 0.5f});
    EXPECT_TRUE(v >= 0.f && v <= 1.f);
}

TEST(CellNoise, ExtremeCoordinates) {
    auto cell = [](float x) { return at(cellnoise(1), {x}); };
    EXPECT_EQ(cell(kNaN), cell(0.f));
    EXPECT_EQ(cell(1e-30f), cell(0.f));
    EXPECT_EQ(cell(1e-40f), cell(0.f));
    EXPECT_EQ(cell(-1e-30f), cell(-1.f));
    EXPECT_EQ(cell(-1e-40f), cell(-1.f));
    // Beyond 2^31 each float is its own cell; infinities are cells too.
    EXPECT_NE(cell(1e30f), cell(std::nextafter(1e30f, kInf)));
    EXPECT_NE(cell(3e9f), cell(3e9f + 256.f));
    EXPECT_NE(cell(kInf), cell(-kInf));
    EXPECT_NE(cell(2147483520.f), cell(2147483648.f));
    for (float x : {1e30f, -1e30f, kInf, -kInf, 2147483520.f, -2147483648.f, 3e9f})
        EXPECT_TRUE(cell(x) >= 0.f && cell(x) < 1.f) << x;
}

// --- Execution: masks, uniform operands, block boundaries, targets ---

TEST(NoiseKernels, MaskedLanesAreUntouched) {
    Coords pts = random_points(150, -9.f, 9.f);  // more active points than one block
    std::vector<uint8_t> mask(pts.size());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = i % 3 != 1;
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D), noise(D, BaseType::Color), pnoise(D, {3, 4, 5, 6}, BaseType::Vector),
                                 cellnoise(D, BaseType::Point)}) {
            TestArg all = run(call, pts), masked = run(call, pts, &mask, -7.f);
            int comps = TypeDesc(call.result).components();
            for (int c = 0; c < comps; ++c)
                for (size_t i = 0; i < pts.size(); ++i)
                    ASSERT_EQ(masked.get(c, int(i)), mask[i] ? all.get(c, int(i)) : -7.f) << call.op << " " << i;
        }
    }
    std::vector<uint8_t> none(pts.size(), 0);
    TestArg r = run(noise(3), pts, &none, -7.f);
    for (float v : r.floats) EXPECT_EQ(v, -7.f);
}

TEST(NoiseKernels, UniformOperandsGiveTheVaryingValues) {
    Coords one = {{1.3f, -2.6f, 7.9f, 0.4f}};
    for (int D = 1; D <= 4; ++D) {
        for (Call call : {noise(D, BaseType::Color), pnoise(D, {3, 4, 5, 6}, BaseType::Color), cellnoise(D, BaseType::Color)}) {
            TestArg varying = run(call, one);
            call.varying = false;
            TestArg uniform = run(call, one);
            EXPECT_FALSE(uniform.varying);
            EXPECT_EQ(uniform.floats, varying.floats) << call.op << " " << D << "-D";
        }
    }
}

TEST(NoiseKernels, MixedUniformAndVaryingOperands) {
    // noise(varying point, uniform t) and noise(uniform u, varying v) against all-varying calls.
    Coords pts = random_points(100, -5.f, 5.f);
    for (auto& p : pts) p[3] = 0.75f;
    TestArg P = operand(BaseType::Point, pts, 0, 3, true), t = operand(BaseType::Float, pts, 3, 1, false);
    TestArg r = TestArg::result(TypeDesc(BaseType::Color), true, int(pts.size()));
    TestServices services;
    run_kernel("noise", {&r, &P, &t}, services, int(pts.size()));
    EXPECT_EQ(r.floats, run(noise(4, BaseType::Color), pts).floats);

    for (auto& p : pts) p[0] = 2.5f;
    TestArg u = operand(BaseType::Float, pts, 0, 1, false), v = operand(BaseType::Float, pts, 1, 1, true);
    TestArg r2 = TestArg::result(TypeDesc(BaseType::Float), true, int(pts.size()));
    run_kernel("cellnoise", {&r2, &u, &v}, services, int(pts.size()));
    EXPECT_EQ(r2.floats, run(cellnoise(2), pts).floats);
}

TEST(NoiseKernels, DeterministicAcrossCallsBlocksAndInstructionSets) {
    Coords pts = random_points(1000, -100.f, 100.f);
    for (int D = 1; D <= 4; ++D) {
        for (const Call& call : {noise(D, BaseType::Color), pnoise(D, {7, 3, 5, 2}, BaseType::Color), cellnoise(D, BaseType::Color)}) {
            TestArg first = run(call, pts);
            EXPECT_EQ(run(call, pts).floats, first.floats);
            for (size_t i = 0; i < pts.size(); i += 97) {  // one point at a time: block boundaries do not matter
                TestArg single = run(call, {pts[i]});
                for (int c = 0; c < 3; ++c) EXPECT_EQ(single.get(c), first.get(c, int(i)));
            }
            // Every compiled instruction set gives the same bits (no FMA contraction, integer hashing).
            for (int64_t target : hwy::SupportedAndGeneratedTargets()) {
                hwy::SetSupportedTargetsForTest(target);
                EXPECT_EQ(run(call, pts).floats, first.floats) << hwy::TargetName(target) << " " << call.op << " " << D;
            }
            hwy::SetSupportedTargetsForTest(0);
        }
    }
}

// --- random ---

TEST(Random, EachComponentOfEachActivePointANewNumberInPointOrder) {
    const int n = 40;
    std::vector<uint8_t> mask(n);
    for (int i = 0; i < n; ++i) mask[size_t(i)] = i % 4 != 0;
    for (BaseType t : {BaseType::Float, BaseType::Color, BaseType::Point}) {
        TestServices services, replay;
        TestArg r = TestArg::result(TypeDesc(t), true, n);
        std::fill(r.floats.begin(), r.floats.end(), -7.f);
        run_kernel("random", {&r}, services, n, &mask);
        int comps = TypeDesc(t).components();
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < comps; ++c) {
                float expected = mask[size_t(i)] ? replay.random01() : -7.f;
                ASSERT_EQ(r.get(c, i), expected) << i << " " << c;
                ASSERT_TRUE(expected < 1.f && (expected >= 0.f || !mask[size_t(i)]));
            }
        EXPECT_EQ(services.seed, replay.seed);  // no numbers drawn for inactive points
    }
}

TEST(Random, UniformResultDrawsOncePerComponent) {
    TestServices services, replay;
    TestArg r = TestArg::result(TypeDesc(BaseType::Color), false, 1);
    run_kernel("random", {&r}, services, 16);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(r.get(c), replay.random01());
    EXPECT_EQ(services.seed, replay.seed);
}

TEST(NoiseKernels, EverySignatureInTheBuiltinsTableHasAKernel) {
    for (const char* name : {"noise", "pnoise", "cellnoise", "random"}) {
        const Builtin* b = BuiltinRegistry::standard().find(name);
        ASSERT_NE(b, nullptr) << name;
        for (const BuiltinSignature& sig : b->signatures) {
            std::vector<TypeDesc> types = {sig.result};
            for (const BuiltinParam& p : sig.params) types.push_back(p.type);
            EXPECT_NE(KernelTable::standard().find(name, types), nullptr) << sig.prototype;
        }
    }
}

}  // namespace
}  // namespace sheen
