// The operators' kernels: shapes of operands, masks, and the rows of the
// operator table in docs/numerics.md.
#include "kernel_testing.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sheen::testing {
namespace {

const TypeDesc F(BaseType::Float), C(BaseType::Color), P(BaseType::Point), M(BaseType::Matrix), S(BaseType::String);

TEST(CoreKernels, ArithmeticOverUniformAndVaryingOperands) {
    TestServices sv;
    TestArg a = TestArg::varying_floats({1, 2, 3, 4});
    TestArg b = TestArg::uniform(F, {10});
    TestArg r = TestArg::result(F, true, 4);
    run_kernel("add", {&r, &a, &b}, sv, 4);
    EXPECT_EQ(r.floats, (std::vector<float>{11, 12, 13, 14}));
    run_kernel("sub", {&r, &b, &a}, sv, 4);
    EXPECT_EQ(r.floats, (std::vector<float>{9, 8, 7, 6}));
    TestArg ru = TestArg::result(F, false, 1), bu = TestArg::uniform(F, {4});
    run_kernel("mul", {&ru, &b, &bu}, sv);
    EXPECT_EQ(ru.get(0), 40.f);
}

TEST(CoreKernels, DivisionByZeroGivesZero) {
    TestServices sv;
    TestArg a = TestArg::varying_floats({1, -1, 0, 5});
    TestArg b = TestArg::varying_floats({0, 0, 0, 2});
    TestArg r = TestArg::result(F, true, 4);
    run_kernel("div", {&r, &a, &b}, sv, 4);
    EXPECT_EQ(r.floats, (std::vector<float>{0, 0, 0, 2.5f}));
}

TEST(CoreKernels, MaskedLanesAreNotWritten) {
    TestServices sv;
    TestArg a = TestArg::varying_floats({1, 2, 3, 4});
    TestArg r = TestArg::varying_floats({-1, -1, -1, -1});
    std::vector<uint8_t> mask = {1, 0, 1, 0};
    run_kernel("neg", {&r, &a}, sv, 4, &mask);
    EXPECT_EQ(r.floats, (std::vector<float>{-1, -1, -3, -1}));
    TestArg x = TestArg::varying_points(P, {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}});
    TestArg y = TestArg::varying_points(P, {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
    TestArg rc = TestArg::varying_points(P, {{9, 9, 9}, {9, 9, 9}, {9, 9, 9}, {9, 9, 9}});
    run_kernel("cross", {&rc, &x, &y}, sv, 4, &mask);
    EXPECT_EQ(rc.get(2, 0), 1.f);  // active: x ^ y = (0, 0, 1)
    EXPECT_EQ(rc.get(2, 1), 9.f);  // inactive: untouched
}

TEST(CoreKernels, DotCrossAndTriples) {
    TestServices sv;
    TestArg x = TestArg::uniform(P, {1, 0, 0}), y = TestArg::uniform(P, {0, 1, 0});
    TestArg d = TestArg::result(F, false, 1), c = TestArg::result(P, false, 1);
    run_kernel("dot", {&d, &x, &y}, sv);
    EXPECT_EQ(d.get(0), 0.f);
    run_kernel("cross", {&c, &x, &y}, sv);
    EXPECT_EQ(c.floats, (std::vector<float>{0, 0, 1}));
    TestArg f = TestArg::uniform(F, {2});
    TestArg t = TestArg::result(C, false, 1);
    run_kernel("assign", {&t, &f}, sv);
    EXPECT_EQ(t.floats, (std::vector<float>{2, 2, 2}));
}

TEST(CoreKernels, MatrixProductInverseAndScale) {
    TestServices sv;
    TestArg m = TestArg::uniform(M, {2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 8, 0, 1, 2, 3, 1});
    TestArg one = TestArg::uniform(F, {1});
    TestArg inv = TestArg::result(M, false, 1), id = TestArg::result(M, false, 1);
    run_kernel("div", {&inv, &one, &m}, sv);  // 1 / m is the inverse
    run_kernel("mul", {&id, &m, &inv}, sv);
    for (int k = 0; k < 16; ++k) EXPECT_NEAR(id.get(k), k % 5 == 0 ? 1.f : 0.f, 1e-6f) << k;
    TestArg identity = TestArg::result(M, false, 1);
    run_kernel("assign", {&identity, &one}, sv);  // a float is that multiple of the identity
    EXPECT_EQ(identity.get(5), 1.f);
    EXPECT_EQ(identity.get(1), 0.f);
}

TEST(CoreKernels, EqualityBroadcastsFloatsAndComparesStrings) {
    TestServices sv;
    TestArg c = TestArg::varying_points(C, {{1, 1, 1}, {1, 0, 1}});
    TestArg one = TestArg::uniform(F, {1});
    TestArg r = TestArg::result(F, true, 2);
    run_kernel("eq", {&r, &c, &one}, sv, 2);
    EXPECT_EQ(r.floats, (std::vector<float>{1, 0}));
    TestArg s1 = TestArg::uniform_string("a"), s2 = TestArg::uniform_string("a");
    TestArg ru = TestArg::result(F, false, 1);
    run_kernel("neq", {&ru, &s1, &s2}, sv);
    EXPECT_EQ(ru.get(0), 0.f);
}

TEST(CoreKernels, ArrayIndexOutOfRangeReportsAndGivesZero) {
    TestServices sv;
    TestArg arr = TestArg::uniform(TypeDesc(BaseType::Float, 3), {5, 6, 7});
    TestArg idx = TestArg::varying_floats({0, 2.9f, 3, -1});
    TestArg r = TestArg::result(F, true, 4);
    run_kernel("aref", {&r, &arr, &idx}, sv, 4);
    EXPECT_EQ(r.floats, (std::vector<float>{5, 7, 0, 0}));
    EXPECT_EQ(sv.errors.size(), 2u);
}

TEST(CoreKernels, ArrayIndexOutOfRangeAtADerivativeCompanionIsNotReported) {
    // One 2 x 2 derivative tile (vm/derivative_tiles.h): only point 0 is the host's.
    TestServices sv;
    TestArg arr = TestArg::uniform(TypeDesc(BaseType::Float, 3), {5, 6, 7});
    TestArg idx = TestArg::varying_floats({2, 3, -1, 9});
    TestArg r = TestArg::result(F, true, 4);
    GridShape tile{2, 2, true, 1, true};
    run_kernel("aref", {&r, &arr, &idx}, sv, 4, nullptr, tile);
    EXPECT_EQ(r.floats, (std::vector<float>{7, 0, 0, 0}));
    EXPECT_TRUE(sv.errors.empty());
    idx.floats[0] = 4;
    run_kernel("aref", {&r, &arr, &idx}, sv, 4, nullptr, tile);
    EXPECT_EQ(sv.errors, std::vector<std::string>{"array index 4 is out of range [0, 2]"});
}

TEST(CoreKernels, ConstructorsInColorSpaces) {
    TestServices sv;
    TestArg space = TestArg::uniform_string("hsv");
    TestArg h = TestArg::uniform(F, {0}), s = TestArg::uniform(F, {1}), v = TestArg::uniform(F, {1});
    TestArg r = TestArg::result(C, false, 1);
    run_kernel("construct", {&r, &space, &h, &s, &v}, sv);
    EXPECT_EQ(r.floats, (std::vector<float>{1, 0, 0}));
    TestArg unknown = TestArg::uniform_string("nosuchspace");
    run_kernel("construct", {&r, &unknown, &h, &s, &v}, sv);
    EXPECT_EQ(sv.errors.size(), 1u);
}

}  // namespace
}  // namespace sheen::testing
