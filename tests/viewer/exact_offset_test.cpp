// ExactOffset: typed decimals read exactly, exact sums with and without exact start texts.

#include <gtest/gtest.h>

#include "viewer/world/exact_offset.h"

namespace nb::viewer {
namespace {

struct DecimalCase {
    const char* typed;
    const char* rational;  // nullptr: not a number
};

TEST(ExactOffsetTest, ReadsTypedDecimalsExactly) {
    const DecimalCase cases[] = {
        {"1", "1"},         {"-0.25", "-1/4"},  {".5", "1/2"},    {"3.", "3"},    {"0.1", "1/10"},
        {"+2", "2"},        {"007.50", "15/2"}, {"-", nullptr},   {".", nullptr}, {"", nullptr},
        {"1.2.3", nullptr}, {"1e3", nullptr},   {"--1", nullptr},
    };
    for (const DecimalCase& c : cases) {
        const auto value = ExactOffset::fromDecimal(c.typed);
        if (c.rational == nullptr) {
            EXPECT_FALSE(value) << c.typed;
        } else {
            ASSERT_TRUE(value) << c.typed;
            EXPECT_EQ(value->text(), c.rational) << c.typed;
        }
    }
    EXPECT_DOUBLE_EQ(ExactOffset::fromDecimal("0.1")->toDouble(), 0.1);
}

TEST(ExactOffsetTest, SumsAreExact) {
    const ExactOffset tenth = *ExactOffset::fromDecimal("0.1");
    // From an exact start text, and from a double start taken as exact.
    EXPECT_EQ(tenth.addedTo("1/3", 0.0)->text(), "13/30");
    EXPECT_EQ(tenth.addedTo("", 1.0)->text(), "11/10");
    EXPECT_EQ(tenth.addedTo("", 0.5)->text(), "3/5");
    EXPECT_FALSE(tenth.addedTo("one", 0.0));
    // The double 0.1 is not 1/10: a start of 0.1 plus a typed 0.1 is not 1/5.
    EXPECT_NE(tenth.addedTo("", 0.1)->text(), "1/5");
    EXPECT_EQ(ExactOffset::fromDecimal("1")->dividedBy(4.0)->text(), "1/4");
    EXPECT_FALSE(tenth.dividedBy(0.0));
    EXPECT_EQ(ExactOffset::fromDouble(0.0).text(), "0");
}

TEST(ExactOffsetTest, CoordinatesAndArithmetic) {
    const ExactOffset third = *ExactOffset::ofCoordinate("1/3", 0.333);
    EXPECT_EQ(ExactOffset::ofCoordinate("", 0.25)->text(), "1/4");  // no text: the double
    EXPECT_FALSE(ExactOffset::ofCoordinate("x", 0.0));
    const ExactOffset half = *ExactOffset::fromDecimal("0.5");
    EXPECT_EQ(third.plus(half).text(), "5/6");
    EXPECT_EQ(third.minus(half).text(), "-1/6");
    EXPECT_EQ(third.times(half).text(), "1/6");
    EXPECT_DOUBLE_EQ(third.times(half).toDouble(), 1.0 / 6.0);
}

}  // namespace
}  // namespace nb::viewer
