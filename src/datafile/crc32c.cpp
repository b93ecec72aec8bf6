#include <array>
#include <cstring>

#include "dynalist/datafile/format.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <nmmintrin.h>
#endif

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

#if defined(__x86_64__) && defined(__GNUC__)
// SSE 4.2's crc32 instruction computes this same CRC (Castagnoli, reflected) 8 bytes at a time,
// about 20x the table; it was 3% of Sample Problem 1 in process. Chosen at run time.
__attribute__((target("sse4.2"))) std::uint32_t crc32c_sse42(const unsigned char* data, std::size_t size) {
  std::uint64_t c = 0xFFFFFFFFU;
  for (; size >= 8; data += 8, size -= 8) {
    std::uint64_t word;
    std::memcpy(&word, data, 8);
    c = _mm_crc32_u64(c, word);
  }
  auto c32 = static_cast<std::uint32_t>(c);
  for (; size > 0; ++data, --size) c32 = _mm_crc32_u8(c32, *data);
  return c32 ^ 0xFFFFFFFFU;
}
#endif
}  // namespace

namespace detail {
std::uint32_t crc32c_bytewise(const unsigned char* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> table = make_table();
  std::uint32_t c = 0xFFFFFFFFU;
  for (std::size_t i = 0; i < size; ++i) c = table[(c ^ data[i]) & 0xFFU] ^ (c >> 8);
  return c ^ 0xFFFFFFFFU;
}
}  // namespace detail

std::uint32_t crc32c(const unsigned char* data, std::size_t size) {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool hardware = __builtin_cpu_supports("sse4.2");
  if (hardware) return crc32c_sse42(data, size);
#endif
  return detail::crc32c_bytewise(data, size);
}

}  // namespace dynalist::datafile
