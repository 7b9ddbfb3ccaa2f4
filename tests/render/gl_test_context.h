#pragma once

#include "viewer/render/egl_headless_context.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace nb::viewer::render::testing {

/// A test fixture with a current EGL surfaceless context, created per test so a test
/// never sees another's GL state. GL tests are named *GlTest* apart from the pure ones.
class GlTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string error;
        _context = EglHeadlessContext::create(error);
        ASSERT_NE(_context, nullptr) << "no headless GL context: " << error;
    }
    void TearDown() override { _context.reset(); }

private:
    std::unique_ptr<EglHeadlessContext> _context;
};

}  // namespace nb::viewer::render::testing
