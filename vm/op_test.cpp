#include "op.h"

#include "registry.h"

#include <gtest/gtest.h>

#include <string>

namespace sheen {
namespace {

TEST(Op, EqualNamesShareOneEntry) {
    std::string name = "mu";
    name += "l";
    Op a("mul"), b(name);
    EXPECT_TRUE(a == b);
    EXPECT_EQ(&a.name(), &b.name());
    EXPECT_FALSE(a == Op("add"));
    EXPECT_TRUE(a == "mul");
    EXPECT_TRUE(a != "madd");
    EXPECT_EQ(Op().name(), "");
}

TEST(Op, KnowsControlFlowAndPartialWrites) {
    for (const char* c : {"if", "loop", "break", "continue", "functioncall", "return", "illuminance", "illuminate",
                          "solar", "gather"})
        EXPECT_TRUE(Op(c).control()) << c;
    EXPECT_FALSE(Op("assign").control());
    EXPECT_TRUE(Op("aassign").partial_write());
    EXPECT_TRUE(Op("setxcomp").partial_write());
    EXPECT_FALSE(Op("aref").partial_write());
}

TEST(Op, CarriesTheBuiltinFlags) {
    EXPECT_TRUE(Op("add").known());
    EXPECT_EQ(Op("add").builtin_flags(), 0u);
    EXPECT_TRUE(Op("printf").builtin_flags() & kSideEffects);
    EXPECT_TRUE(Op("Du").builtin_flags() & kNeedsDerivatives);
    EXPECT_TRUE(Op("diffuse").builtin_flags() & kCallsLights);
    EXPECT_FALSE(Op("no_such_op").known());
    EXPECT_TRUE(Op::assign() == "assign");
}

}  // namespace
}  // namespace sheen
