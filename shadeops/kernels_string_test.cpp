// Tests of the string kernels. Expected texts are C printf's (checked with
// Python's % operator on numpy.float32 values, which formats like C).
#include "kernel_testing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace sheen {
namespace {

using testing::TestArg;
using testing::TestServices;

const TypeDesc kFloat(BaseType::Float), kString(BaseType::String), kColor(BaseType::Color),
    kPoint(BaseType::Point), kMatrix(BaseType::Matrix);

TestArg str(std::string_view s) { return TestArg::uniform_string(s); }
TestArg num(float x) { return TestArg::uniform(kFloat, {x}); }

TestArg varying_strings(const std::vector<std::string>& values) {
    TestArg a{kString, true, int(values.size()), {}, {}};
    for (auto& v : values) a.strings.push_back(intern(v));
    return a;
}

// format(pattern, args...) on uniform operands; the errors land in `services`.
std::string format1(TestServices& services, std::string_view pattern, std::vector<TestArg> args = {}) {
    TestArg r = TestArg::result(kString, false, 1), p = str(pattern);
    std::vector<TestArg*> ops{&r, &p};
    for (auto& a : args) ops.push_back(&a);
    testing::run_kernel("format", ops, services);
    return *r.strings[0];
}

std::string format1(std::string_view pattern, std::vector<TestArg> args = {}) {
    TestServices services;
    std::string out = format1(services, pattern, std::move(args));
    EXPECT_TRUE(services.errors.empty()) << pattern << ": " << services.errors.front();
    return out;
}

TEST(StringKernels, ConcatUniform) {
    TestServices s;
    TestArg r = TestArg::result(kString, false, 1), a = str("ab"), b = str(""), c = str("cd"), d = str("e");
    testing::run_kernel("concat", {&r, &a, &b}, s);
    EXPECT_EQ(*r.strings[0], "ab");
    testing::run_kernel("concat", {&r, &a, &b, &c, &d}, s);
    EXPECT_EQ(*r.strings[0], "abcde");
    EXPECT_EQ(r.strings[0], intern("abcde"));  // interned: comparable by address
}

TEST(StringKernels, ConcatMixedUnderMask) {
    TestServices s;
    TestArg r = varying_strings({"keep0", "keep1", "keep2"});
    TestArg a = varying_strings({"x", "y", "z"}), b = str("-");
    std::vector<uint8_t> mask{1, 0, 1};
    testing::run_kernel("concat", {&r, &a, &b, &a}, s, 3, &mask);
    EXPECT_EQ(*r.strings[0], "x-x");
    EXPECT_EQ(*r.strings[1], "keep1");
    EXPECT_EQ(*r.strings[2], "z-z");
}

TEST(StringKernels, FormatFloatCodes) {
    EXPECT_EQ(format1("%f", {num(0.1f)}), "0.100000");
    EXPECT_EQ(format1("%5.2f|", {num(3.14159f)}), " 3.14|");
    EXPECT_EQ(format1("%-6.1f|", {num(2.5f)}), "2.5   |");
    EXPECT_EQ(format1("%+.1f", {num(2.25f)}), "+2.2");
    EXPECT_EQ(format1("%08.3f", {num(-3.5f)}), "-003.500");
    EXPECT_EQ(format1("%e", {num(1234.5f)}), "1.234500e+03");
    EXPECT_EQ(format1("%g", {num(3.14159f)}), "3.14159");
    EXPECT_EQ(format1("100%% of %s", {str("it")}), "100% of it");
    EXPECT_EQ(format1("%5s|%-3s|%.2s", {str("ab"), str("c"), str("xyz")}), "   ab|c  |xy");
}

TEST(StringKernels, FormatTriplesAndMatrices) {
    EXPECT_EQ(format1("%p", {TestArg::uniform(kPoint, {1, 2, 3})}), "1.000000 2.000000 3.000000");
    EXPECT_EQ(format1("%.2p", {TestArg::uniform(kPoint, {1, 2, 3})}), "1.00 2.00 3.00");
    EXPECT_EQ(format1("%.1c", {TestArg::uniform(kColor, {0.5f, 0.25f, 1})}), "0.5 0.2 1.0");
    EXPECT_EQ(format1("%p", {TestArg::uniform(TypeDesc(BaseType::Normal), {0, -1, 0})}),
              "0.000000 -1.000000 0.000000");
    std::vector<float> identity(16, 0.f);
    for (int i = 0; i < 4; ++i) identity[size_t(i * 5)] = 1.f;
    EXPECT_EQ(format1("%.0m", {TestArg::uniform(kMatrix, identity)}), "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
    // An array prints all its elements.
    EXPECT_EQ(format1("%.1f", {TestArg::uniform(TypeDesc(BaseType::Float, 3), {1, 2, 3})}), "1.0 2.0 3.0");
}

TEST(StringKernels, FormatIntegersTruncate) {
    EXPECT_EQ(format1("%d", {num(2.9f)}), "2");
    EXPECT_EQ(format1("%d", {num(-2.9f)}), "-2");
    EXPECT_EQ(format1("%d", {num(-0.5f)}), "0");
    EXPECT_EQ(format1("%i", {num(16777217.f)}), "16777216");  // the float holds 2^24
    EXPECT_EQ(format1("%4d|%-4d|%03d", {num(7), num(7), num(7)}), "   7|7   |007");
    EXPECT_EQ(format1("%d", {num(1e30f)}), "1000000015047466219876688855040");
    EXPECT_EQ(format1("%d", {TestArg::uniform(kPoint, {1.5f, -1.5f, 3})}), "1 -1 3");
}

TEST(StringKernels, FormatExtremes) {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(format1("%f %f %f", {num(nan), num(inf), num(-inf)}), "nan inf -inf");
    EXPECT_EQ(format1("%f", {num(-nan)}), "nan");  // glibc alone would print -nan
    EXPECT_EQ(format1("%5d|%-5g|%+e", {num(inf), num(nan), num(inf)}), "  inf|nan  |+inf");
    EXPECT_EQ(format1("%d %i", {num(nan), num(-inf)}), "nan -inf");
    EXPECT_EQ(format1("%f", {num(1e30f)}), "1000000015047466219876688855040.000000");
    EXPECT_EQ(format1("%f %e", {num(1e-30f), num(1e-30f)}), "0.000000 1.000000e-30");
    EXPECT_EQ(format1("%g", {num(1e-40f)}), "9.99995e-41");  // a denormal prints its value
    EXPECT_EQ(format1("%.1f", {num(-0.f)}), "-0.0");            // C keeps the sign of zero
}

TEST(StringKernels, FormatNumericMismatchPrintsComponents) {
    EXPECT_EQ(format1("%p", {num(1)}), "1.000000");
    EXPECT_EQ(format1("%.1f", {TestArg::uniform(kColor, {1, 2, 3})}), "1.0 2.0 3.0");
}

TEST(StringKernels, FormatTextMismatchIsAnError) {
    TestServices s;
    EXPECT_EQ(format1(s, "[%f] [%6s]", {str("x"), num(1)}), "[<type mismatch>] [<type mismatch>]");
    ASSERT_EQ(s.errors.size(), 2u);
    EXPECT_EQ(s.errors[0], "format: %f given a string");
    EXPECT_EQ(s.errors[1], "format: %s given a float");
}

TEST(StringKernels, FormatArgumentCountErrors) {
    TestServices s;
    EXPECT_EQ(format1(s, "a %f b %f c", {num(1)}), "a 1.000000 b  c");
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_NE(s.errors[0].find("more format codes than arguments"), std::string::npos);
    TestServices extra;
    EXPECT_EQ(format1(extra, "a", {num(1)}), "a");
    ASSERT_EQ(extra.errors.size(), 1u);
    EXPECT_NE(extra.errors[0].find("more arguments than format codes"), std::string::npos);
}

TEST(StringKernels, FormatUnknownCodeKeptAsText) {
    TestServices s;
    EXPECT_EQ(format1(s, "%q %f %", {num(1)}), "%q 1.000000 %");
    ASSERT_EQ(s.errors.size(), 2u);
    EXPECT_EQ(s.errors[0], "format: unknown conversion \"%q\" printed as text");
    EXPECT_EQ(s.errors[1], "format: unknown conversion \"%\" printed as text");
}

TEST(StringKernels, FormatVaryingUnderMask) {
    TestServices s;
    TestArg r = varying_strings({"a", "b", "c", "d"});
    TestArg pattern = varying_strings({"%.1f/%s", "%.1f/%s", "<%.0f %s>", "%.1f/%s"});
    TestArg x = TestArg::varying_floats({1, 2, 3, 4}), name = str("n");
    std::vector<uint8_t> mask{1, 1, 1, 0};
    testing::run_kernel("format", {&r, &pattern, &x, &name}, s, 4, &mask);
    EXPECT_EQ(*r.strings[0], "1.0/n");
    EXPECT_EQ(*r.strings[1], "2.0/n");
    EXPECT_EQ(*r.strings[2], "<3 n>");
    EXPECT_EQ(*r.strings[3], "d");
    EXPECT_TRUE(s.errors.empty());
}

TEST(StringKernels, FormatErrorsReportedOncePerCall) {
    TestServices s;
    TestArg r = TestArg::result(kString, true, 3), pattern = str("%f %f"), x = TestArg::varying_floats({1, 2, 3});
    testing::run_kernel("format", {&r, &pattern, &x}, s, 3);
    EXPECT_EQ(*r.strings[2], "3.000000 ");
    EXPECT_EQ(s.errors.size(), 1u);
}

TEST(StringKernels, PrintfUniformPrintsOnce) {
    TestServices s;
    TestArg pattern = str("x=%.1f\n"), x = num(2);
    testing::run_kernel("printf", {&pattern, &x}, s, 4);
    ASSERT_EQ(s.printed.size(), 1u);
    EXPECT_EQ(s.printed[0], "x=2.0\n");
}

TEST(StringKernels, PrintfUniformUnderEmptyMaskPrintsNothing) {
    TestServices s;
    TestArg pattern = str("hello");
    std::vector<uint8_t> mask{0, 0};
    testing::run_kernel("printf", {&pattern}, s, 2, &mask);
    EXPECT_TRUE(s.printed.empty());
}

TEST(StringKernels, PrintfVaryingPrintsPerActivePointInOrder) {
    TestServices s;
    TestArg pattern = str("%.0f %s;"), x = TestArg::varying_floats({10, 11, 12, 13});
    TestArg names = varying_strings({"a", "b", "c", "d"});
    std::vector<uint8_t> mask{1, 0, 1, 1};
    testing::run_kernel("printf", {&pattern, &x, &names}, s, 4, &mask);
    EXPECT_EQ(s.printed, (std::vector<std::string>{"10 a;", "12 c;", "13 d;"}));
}

TEST(StringKernels, PrintfVaryingPattern) {
    TestServices s;
    TestArg pattern = varying_strings({"<%.0f>", "[%.0f]"}), x = num(5);
    testing::run_kernel("printf", {&pattern, &x}, s, 2);
    EXPECT_EQ(s.printed, (std::vector<std::string>{"<5>", "[5]"}));
}

float match1(TestServices& s, std::string_view pattern, std::string_view subject) {
    TestArg r = TestArg::result(kFloat, false, 1), p = str(pattern), t = str(subject);
    testing::run_kernel("match", {&r, &p, &t}, s);
    return r.floats[0];
}

TEST(StringKernels, MatchIsUnanchoredExtended) {
    TestServices s;
    EXPECT_EQ(match1(s, "b", "abc"), 1.f);
    EXPECT_EQ(match1(s, "^b", "abc"), 0.f);
    EXPECT_EQ(match1(s, "c$", "abc"), 1.f);
    EXPECT_EQ(match1(s, "^(ab|xy)+c$", "ababc"), 1.f);
    EXPECT_EQ(match1(s, "[0-9]{2}", "a1b"), 0.f);
    EXPECT_EQ(match1(s, "[0-9]{2}", "a12b"), 1.f);
    EXPECT_EQ(match1(s, "a?d", "xyz"), 0.f);
    EXPECT_EQ(match1(s, "", "anything"), 1.f);
    EXPECT_EQ(match1(s, "^$", ""), 1.f);
    EXPECT_EQ(match1(s, "x", ""), 0.f);
    EXPECT_TRUE(s.errors.empty());
}

TEST(StringKernels, MatchInvalidPatternIsAnErrorOncePerCall) {
    TestServices s;
    TestArg r = TestArg::varying_floats({7, 7, 7}), p = str("(ab"), t = varying_strings({"ab", "(ab", "x"});
    testing::run_kernel("match", {&r, &p, &t}, s, 3);
    EXPECT_EQ(r.floats, (std::vector<float>{0, 0, 0}));
    ASSERT_EQ(s.errors.size(), 1u);
    EXPECT_EQ(s.errors[0].rfind("match: invalid regular expression \"(ab\": ", 0), 0u);
}

TEST(StringKernels, MatchVaryingPatternUnderMask) {
    TestServices s;
    TestArg r = TestArg::varying_floats({7, 7, 7, 7});
    TestArg p = varying_strings({"^a", "^a", "b$", "["}), t = str("ab");
    std::vector<uint8_t> mask{1, 0, 1, 1};
    testing::run_kernel("match", {&r, &p, &t}, s, 4, &mask);
    EXPECT_EQ(r.floats, (std::vector<float>{1, 7, 1, 0}));
    EXPECT_EQ(s.errors.size(), 1u);
}

}  // namespace
}  // namespace sheen
