// The translation unit the tests' precompiled header is built for
// (cmake/LblcheckTesting.cmake, lblcheck_add_test_pch): it is linked into an
// executable of its own only so that the header gets the tests' flags.
#include <gtest/gtest.h>

TEST(PrecompiledHeader, IsUsable) { SUCCEED(); }
