// The header + payload + checksum wrapping shared by the C.D.F. and the M.D.F.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "byte_io.hpp"

namespace dynalist::datafile::detail {

enum class FileKind { cdf, mdf };

// Prepends the header and appends the CRC-32C.
std::vector<unsigned char> seal(FileKind kind, const std::vector<unsigned char>& payload);
// The same in one buffer, for a payload too large to copy (an M.D.F. of a long train is tens of
// megabytes): begin_sealed writes the header into an empty w, the caller writes the payload after
// it, and finish_sealed sets the header's payload length and appends the CRC-32C.
void begin_sealed(ByteWriter& w, FileKind kind);
void finish_sealed(ByteWriter& w);

struct PayloadView {
  const unsigned char* data;
  std::size_t size;
  std::uint32_t version;  // 1 .. format_version: the layout the payload follows
};

// Checks, in order: magic, kind, version, length (truncated / trailing bytes), checksum.
// Throws DataFileError(label, reason); only a payload that passed all of them is returned.
PayloadView open_sealed(const std::vector<unsigned char>& bytes, FileKind expected, const std::string& label);

}  // namespace dynalist::datafile::detail
