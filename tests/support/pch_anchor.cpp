// The translation unit the tests' precompiled header is built for
// (cmake/LblcheckTesting.cmake, lblcheck_add_test_pch): it is compiled into
// an executable of its own only so that the header gets the tests' flags, and
// holds nothing but the header itself (which the build includes first).
