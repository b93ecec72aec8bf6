// Whether this test executable runs under AddressSanitizer (the CI's second build, with
// UndefinedBehaviorSanitizer). There the same code runs about ten times slower, so a test whose
// point is the numbers of a large model checks them in the plain build and runs a smaller
// instance of the same code paths under the sanitizers.
#pragma once

namespace dynalist::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitizedBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
#else
inline constexpr bool kSanitizedBuild = false;
#endif

}  // namespace dynalist::testing
