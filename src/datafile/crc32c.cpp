#include <array>

#include "dynalist/datafile/format.hpp"

namespace dynalist::datafile {

namespace {
// Byte-at-a-time table for the reflected Castagnoli polynomial. CRC-32C detects every
// error burst up to 32 bits, so every single changed byte is caught.
std::array<std::uint32_t, 256> make_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1U) ? (c >> 1) ^ 0x82F63B78U : c >> 1;
    t[i] = c;
  }
  return t;
}
}  // namespace

std::uint32_t crc32c(const unsigned char* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = make_table();
  std::uint32_t c = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}

}  // namespace dynalist::datafile
