// nb::Rational: parsing, canonical text, exact arithmetic.
#include <gtest/gtest.h>

#include <cmath>

#include "nb/rational.h"

namespace nb {
namespace {

struct ParseCase {
    const char* text;
    const char* canonical;
};

class RationalParse : public ::testing::TestWithParam<ParseCase> {};

TEST_P(RationalParse, Canonicalizes) {
    auto r = Rational::parse(GetParam().text);
    ASSERT_TRUE(r.ok()) << r.error().describe();
    EXPECT_EQ(r->text(), GetParam().canonical);
}

INSTANTIATE_TEST_SUITE_P(Cases, RationalParse,
                         ::testing::Values(ParseCase{"0", "0"}, ParseCase{"-0", "0"},
                                           ParseCase{"+7", "7"}, ParseCase{"2/4", "1/2"},
                                           ParseCase{"-6/4", "-3/2"}, ParseCase{"10/5", "2"},
                                           ParseCase{"0/17", "0"},
                                           ParseCase{"123456789012345678901234567890/3",
                                                     "41152263004115226300411522630"}));

TEST(Rational, RejectsBadText) {
    for (const char* bad : {"", "1/0", "a", "1/-2", "1.5", "1/", "/2", "1 /2", "--1", "1e5"}) {
        auto r = Rational::parse(bad);
        EXPECT_FALSE(r.ok()) << bad;
        if (!r.ok()) {
            EXPECT_EQ(r.error().code, ErrorCode::InvalidArgument);
        }
    }
}

TEST(Rational, ExactArithmetic) {
    Rational third(1, 3);
    Rational sum = third + third + third;
    EXPECT_EQ(sum.text(), "1");
    EXPECT_EQ((Rational(1, 10) * Rational(3)).text(), "3/10");
    EXPECT_EQ((Rational(1) - Rational(1, 3)).text(), "2/3");
    EXPECT_EQ((Rational(2, 3) / Rational(4, 9)).text(), "3/2");
    EXPECT_EQ((-Rational(2, 3)).text(), "-2/3");
    EXPECT_TRUE(Rational(1, 3) < Rational(1, 2));
    EXPECT_FALSE(Rational(1, 2) < Rational(1, 3));
    EXPECT_THROW(Rational(1) / Rational(0), Exception);
    EXPECT_THROW(Rational(1, 0), Exception);
}

TEST(Rational, FromDoubleIsExact) {
    auto tenth = Rational::fromDouble(0.1);
    ASSERT_TRUE(tenth.ok());
    // 0.1 is not 1/10 in binary: the exact dyadic value has a power-of-two denominator.
    EXPECT_EQ(tenth->text(), "3602879701896397/36028797018963968");
    EXPECT_EQ(tenth->toDouble(), 0.1);
    EXPECT_FALSE(Rational::fromDouble(std::nan("")).ok());
    EXPECT_EQ(Rational::fromDouble(-2.5)->text(), "-5/2");
}

TEST(Rational, DoubleApproximation) {
    EXPECT_DOUBLE_EQ(Rational(1, 3).toDouble(), 1.0 / 3.0);
    EXPECT_EQ(Rational(-7).toDouble(), -7.0);
    EXPECT_EQ(Rational(-7).sign(), -1);
    EXPECT_EQ(Rational().sign(), 0);
}

}  // namespace
}  // namespace nb
