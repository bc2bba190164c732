// An Execution keeps what it found in the last grid it ran (the globals'
// bindings) while that grid's stamp is unchanged (Grid::stamp): these runs
// change the grid, or put another one at the same address, between runs,
// and each must read the values bound at its time.
#include "grid.h"
#include "run_testing.h"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <utility>

namespace sheen {
namespace {

// o = s, at the first point.
struct Runner : testing::Runner {
    Runner() : testing::Runner("surface s(output varying float o = 0) { o = s; }") {}
    float o(const Grid& g) {
        EXPECT_TRUE(exec->run(g));
        return exec->value("o")->at(0, 0);
    }
};

Grid with_s(float s) {
    Grid g = Grid::batch(1);
    g.set_uniform("s", {s});
    return g;
}

TEST(GridStamp, AChangedValueIsRead) {
    Runner r;
    Grid g = with_s(1);
    EXPECT_EQ(r.o(g), 1);
    g.set_uniform("s", {2});
    EXPECT_EQ(r.o(g), 2);
}

TEST(GridStamp, AGlobalBoundAfterARunIsRead) {
    Runner r;
    Grid g = Grid::batch(1);
    EXPECT_EQ(r.o(g), 0);  // unbound: 0
    g.set_uniform("s", {3});
    EXPECT_EQ(r.o(g), 3);
}

TEST(GridStamp, AnotherGridAtTheSameAddressIsLookedUpAgain) {
    Runner r;
    std::optional<Grid> slot;
    slot.emplace(with_s(4));
    EXPECT_EQ(r.o(*slot), 4);
    slot.reset();
    slot.emplace(Grid::batch(1));
    EXPECT_EQ(r.o(*slot), 0);
    slot->set_uniform("s", {5});
    EXPECT_EQ(r.o(*slot), 5);
}

TEST(GridStamp, BothEndsOfAMoveAndACopyAreNewGrids) {
    Runner r;
    Grid a = with_s(6);
    EXPECT_EQ(r.o(a), 6);
    uint64_t before = a.stamp();
    Grid b = std::move(a);
    EXPECT_NE(a.stamp(), before);
    EXPECT_EQ(r.o(b), 6);
    EXPECT_EQ(r.o(a), 0);  // moved from: nothing bound (libstdc++ leaves the maps empty)
    Grid c = b;
    EXPECT_NE(c.stamp(), b.stamp());
    c.set_uniform("s", {7});
    EXPECT_EQ(r.o(c), 7);
    EXPECT_EQ(r.o(b), 6);
}

TEST(GridStamp, AGlobalBoundAgainKeepsTheStampAndANewOneGetsANewStamp) {
    Runner r;
    Grid g = with_s(1);
    EXPECT_EQ(r.o(g), 1);
    uint64_t before = g.stamp();
    g.set_uniform("s", {8});  // the same node of the map: what the Execution found still holds
    EXPECT_EQ(g.stamp(), before);
    EXPECT_EQ(r.o(g), 8);
    g.set_uniform("t", {0});
    EXPECT_NE(g.stamp(), before);
    EXPECT_EQ(r.o(g), 8);
}

TEST(GridStamp, AViewOfTheHostsPlanesIsReadAtEveryRun) {
    Runner r;
    float s[2] = {0.5f, 0.25f};
    Grid g = Grid::batch(2);
    g.bind_varying("s", s, 2);
    EXPECT_EQ(g.find("s")->values.data(), s);  // no copy
    EXPECT_EQ(r.o(g), 0.5f);
    s[0] = 9;
    EXPECT_EQ(r.o(g), 9);
    Grid copy = g;  // a copy views the same planes; an owned value is copied
    EXPECT_EQ(copy.find("s")->values.data(), s);
    g.set_varying("s", {1, 2});
    Grid owned = g;
    EXPECT_NE(owned.find("s")->values.data(), g.find("s")->values.data());
    g.set_varying("s", {3, 4});
    EXPECT_EQ(r.o(owned), 1);
    EXPECT_EQ(r.o(g), 3);
    EXPECT_THROW(g.bind_varying("s", s, 3), UsageError);  // not whole planes of 2 points
}

}  // namespace
}  // namespace sheen
