// Guards against absurd requests (SizeLimits, raised by --max-size): checked on the deck's
// counts before any stage sizes an array from them, so a small deck can never ask for gigabytes.
#pragma once
#include "dynalist/core/limits.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// Throws InputError at the offending count: "NFREQ = 2000000000 exceeds the size limit 1000000
// (raise it with --max-size)".
void check_size_limits(const deck::Case& c, const SizeLimits& limits);

}  // namespace dynalist::cli
