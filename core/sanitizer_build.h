// Whether this translation unit is built with AddressSanitizer: GCC says so
// with __SANITIZE_ADDRESS__, clang only through __has_feature.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define LBLCHECK_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LBLCHECK_ADDRESS_SANITIZER 1
#endif
#endif
