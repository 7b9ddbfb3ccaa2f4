// Result, the viewer's one error idiom: truthy on success, the value or the error inside.
#include "viewer/world/result.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace nb::viewer {
namespace {

Result<int> half(int n) {
    if (n % 2 != 0) {
        return Failure{std::to_string(n) + " is odd"};
    }
    return n / 2;
}

Result<> check(bool good) {
    if (!good) {
        return Failure{"not good"};
    }
    return {};
}

TEST(Result, TruthyOnSuccessWithTheValue) {
    const Result<int> r = half(8);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(*r, 4);
    EXPECT_EQ(r.value(), 4);
}

TEST(Result, FalsyOnFailureWithTheError) {
    const Result<int> r = half(7);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "7 is odd");
    EXPECT_EQ(r.valueOr(-1), -1);
}

TEST(Result, VoidResults) {
    EXPECT_TRUE(check(true));
    const Result<> failed = check(false);
    ASSERT_FALSE(failed);
    EXPECT_EQ(failed.error(), "not good");
}

TEST(Result, MoveOnlyValuesAndOtherErrorTypes) {
    struct Code {
        int value;
    };
    Result<std::unique_ptr<int>, Code> made = std::make_unique<int>(3);
    ASSERT_TRUE(made);
    std::unique_ptr<int> taken = std::move(made).value();
    EXPECT_EQ(*taken, 3);
    const Result<std::unique_ptr<int>, Code> refused = Failure{Code{42}};
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().value, 42);
}

}  // namespace
}  // namespace nb::viewer
