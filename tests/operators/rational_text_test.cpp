#include "nb/ops/rational_text.h"

#include <gtest/gtest.h>

namespace nb::ops {
namespace {

TEST(RationalText, ValidatesTheWireForm) {
    EXPECT_TRUE(rational::isValid("0"));
    EXPECT_TRUE(rational::isValid("-12/7"));
    EXPECT_TRUE(rational::isValid("4/2"));
    EXPECT_FALSE(rational::isValid(""));
    EXPECT_FALSE(rational::isValid("1/0"));
    EXPECT_FALSE(rational::isValid("1.5"));
    EXPECT_FALSE(rational::isValid("1/-2"));
    EXPECT_FALSE(rational::isValid("--1"));
    EXPECT_FALSE(rational::isValid("/3"));
}

TEST(RationalText, CanonicalFormIsLowestTerms) {
    EXPECT_EQ(rational::canonical("4/2"), "2");
    EXPECT_EQ(rational::canonical("-6/4"), "-3/2");
    EXPECT_EQ(rational::canonical("-0"), "0");
    EXPECT_EQ(rational::canonical("007"), "7");
    EXPECT_EQ(rational::canonical("x"), std::nullopt);
}

TEST(RationalText, DoublesConvertExactly) {
    EXPECT_EQ(rational::fromDouble(0.5), "1/2");
    EXPECT_EQ(rational::fromDouble(0.1), "3602879701896397/36028797018963968");
    EXPECT_EQ(rational::fromDouble(-3.0), "-3");
    EXPECT_DOUBLE_EQ(rational::toDouble(rational::fromDouble(0.1)), 0.1);
    EXPECT_THROW(rational::fromDouble(std::numeric_limits<double>::infinity()),
                 std::invalid_argument);
}

TEST(RationalText, DecimalTextConvertsExactly) {
    EXPECT_EQ(rational::fromDecimal("0.1"), "1/10");
    EXPECT_EQ(rational::fromDecimal("-1.25"), "-5/4");
    EXPECT_EQ(rational::fromDecimal("2e-3"), "1/500");
    EXPECT_EQ(rational::fromDecimal("3E2"), "300");
    EXPECT_EQ(rational::fromDecimal("abc"), std::nullopt);
    EXPECT_EQ(rational::fromDecimal("1.2.3"), std::nullopt);
}

TEST(RationalText, Arithmetic) {
    EXPECT_EQ(rational::add("1/3", "1/6"), "1/2");
    EXPECT_EQ(rational::multiply("2/3", "3/4"), "1/2");
    EXPECT_EQ(rational::divide("1", "3"), "1/3");
    EXPECT_EQ(rational::subtract("1", "1/3"), "2/3");
    EXPECT_LT(rational::compare("1/3", "1/2"), 0);
    EXPECT_THROW(rational::divide("1", "0"), std::invalid_argument);
}

}  // namespace
}  // namespace nb::ops
