#include "dynalist/core/utf8.hpp"

namespace dynalist::core {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";

struct Lead {
  int continuations;         // bytes that follow the lead byte
  unsigned char low, high;   // range of the first continuation byte (the rest are 80..BF)
};

// Table 3-7 of the Unicode Standard (well-formed UTF-8 byte sequences); continuations -1: the
// byte starts no sequence.
Lead lead_of(unsigned char b) {
  if (b >= 0xC2 && b <= 0xDF) return {1, 0x80, 0xBF};
  if (b == 0xE0) return {2, 0xA0, 0xBF};
  if (b == 0xED) return {2, 0x80, 0x9F};  // no surrogates
  if (b >= 0xE1 && b <= 0xEF) return {2, 0x80, 0xBF};
  if (b == 0xF0) return {3, 0x90, 0xBF};
  if (b >= 0xF1 && b <= 0xF3) return {3, 0x80, 0xBF};
  if (b == 0xF4) return {3, 0x80, 0x8F};  // nothing above U+10FFFF
  return {-1, 0, 0};
}

}  // namespace

std::string valid_utf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < 0x80) {
      out += text[i++];
      continue;
    }
    const Lead lead = lead_of(b);
    if (lead.continuations < 0) {
      out += kReplacement;
      ++i;
      continue;
    }
    // The longest prefix of a well-formed sequence is replaced as one; the byte that breaks it is
    // read again as the start of what follows.
    std::size_t k = 1;
    for (; k <= static_cast<std::size_t>(lead.continuations) && i + k < text.size(); ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      const unsigned char low = k == 1 ? lead.low : 0x80, high = k == 1 ? lead.high : 0xBF;
      if (c < low || c > high) break;
    }
    if (k == static_cast<std::size_t>(lead.continuations) + 1) {
      out.append(text.substr(i, k));
    } else {
      out += kReplacement;
    }
    i += k;
  }
  return out;
}

}  // namespace dynalist::core
