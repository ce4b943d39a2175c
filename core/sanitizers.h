#pragma once
// Whether this build runs under AddressSanitizer, whose shadow memory reserves terabytes of
// address space: an address-space cap (RLIMIT_AS) must not be set there.

namespace mjnav {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace mjnav
