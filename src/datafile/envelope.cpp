#include "envelope.hpp"

#include <cstdint>
#include <cstring>

#include "byte_io.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"

namespace dynalist::datafile::detail {

namespace {
constexpr char magic[8] = {'D', 'Y', 'N', 'A', 'L', 'I', 'S', 'T'};
constexpr char cdf_tag[4] = {'C', 'D', 'F', '\0'};
constexpr char mdf_tag[4] = {'M', 'D', 'F', '\0'};

const char* tag(FileKind k) { return k == FileKind::cdf ? cdf_tag : mdf_tag; }
const char* kind_name(FileKind k) { return k == FileKind::cdf ? "a C.D.F." : "an M.D.F."; }

std::uint32_t le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t le64(const unsigned char* p) {
  return static_cast<std::uint64_t>(le32(p)) | static_cast<std::uint64_t>(le32(p + 4)) << 32;
}
}  // namespace

void begin_sealed(ByteWriter& w, FileKind kind) {
  w.raw(magic, sizeof magic);
  w.raw(tag(kind), 4);
  w.u32(format_version);
  w.u64(0);  // the payload length, set by finish_sealed
}

void finish_sealed(ByteWriter& w) {
  auto& bytes = w.bytes();
  const std::uint64_t length = bytes.size() - header_size;
  for (std::size_t i = 0; i < 8; ++i) bytes[16 + i] = static_cast<unsigned char>(length >> (8 * i));
  const std::uint32_t crc = crc32c(bytes.data(), bytes.size());
  w.u32(crc);
}

std::vector<unsigned char> seal(FileKind kind, const std::vector<unsigned char>& payload) {
  ByteWriter w;
  w.reserve(header_size + payload.size() + trailer_size);  // one allocation
  begin_sealed(w, kind);
  w.raw(payload.data(), payload.size());
  finish_sealed(w);
  return std::move(w.bytes());
}

PayloadView open_sealed(const std::vector<unsigned char>& bytes, FileKind expected, const std::string& label) {
  auto fail = [&](const std::string& reason) { throw DataFileError(label, reason); };
  const std::size_t n = bytes.size();
  const std::size_t minimum = header_size + trailer_size;

  // A short file that starts like ours is a truncated one; anything else is foreign.
  const std::size_t magic_seen = n < sizeof magic ? n : sizeof magic;
  if (n == 0) fail("empty file (expected " + std::string(kind_name(expected)) + ")");
  if (std::memcmp(bytes.data(), magic, magic_seen) != 0) fail("not a dynalist data file (bad magic)");
  if (n < minimum)
    fail("truncated: expected at least " + std::to_string(minimum) + " bytes, found " + std::to_string(n));

  const unsigned char* kind = bytes.data() + 8;
  const bool is_cdf = std::memcmp(kind, cdf_tag, 4) == 0, is_mdf = std::memcmp(kind, mdf_tag, 4) == 0;
  if (!is_cdf && !is_mdf) fail("unknown data file kind (neither a C.D.F. nor an M.D.F.)");
  const FileKind found = is_cdf ? FileKind::cdf : FileKind::mdf;
  if (found != expected) fail(std::string("is ") + kind_name(found) + ", expected " + kind_name(expected));

  // The version comes before the checksum: a newer layout may checksum differently.
  const std::uint32_t version = le32(bytes.data() + 12);
  if (version == 0) fail("format version 0 is not valid");
  if (version > format_version)
    fail("format version " + std::to_string(version) + " is newer than this program (" +
         std::to_string(format_version) + ")");

  const std::uint64_t length = le64(bytes.data() + 16);
  const std::uint64_t available = n - minimum;  // payload bytes the file can hold
  if (length > available) {
    // Report the expected size without overflowing on an absurd length.
    const std::string expected_size = length > UINT64_MAX - minimum ? std::string("more than 2^64")
                                                                      : std::to_string(length + minimum);
    fail("truncated: expected " + expected_size + " bytes, found " + std::to_string(n));
  }
  if (length < available)
    fail("trailing bytes: expected " + std::to_string(length + minimum) + " bytes, found " + std::to_string(n));

  const std::size_t body = header_size + static_cast<std::size_t>(length);
  if (crc32c(bytes.data(), body) != le32(bytes.data() + body)) fail("checksum mismatch (file corrupt)");
  return {bytes.data() + header_size, static_cast<std::size_t>(length), version};
}

}  // namespace dynalist::datafile::detail
