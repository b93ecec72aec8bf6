// Deck text where output formats need UTF-8. A deck is bytes (an old deck may be Latin-1 or
// EBCDIC-converted); the listing prints them as they are, while the JSON and the plots, whose
// formats require UTF-8, show each invalid sequence as U+FFFD.
#pragma once
#include <string>
#include <string_view>

namespace dynalist::core {

// `text` with each maximal invalid subsequence replaced by U+FFFD (EF BF BD), the practice of the
// Unicode Standard's section 3.9 ("U+FFFD substitution of maximal subparts"): a byte that cannot
// start a sequence, a truncated sequence, an overlong form, a surrogate or a code point above
// U+10FFFF. Valid UTF-8 comes back unchanged. nlohmann::json's error_handler_t::replace (every
// JSON dump) follows the same rule, so a title reads the same in the JSON and on a plot.
std::string valid_utf8(std::string_view text);

}  // namespace dynalist::core
