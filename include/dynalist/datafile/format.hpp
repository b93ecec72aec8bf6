// The binary form of the data files (docs/file-formats.md): a 24-byte header (magic
// "DYNALIST", kind "CDF\0"/"MDF\0", format version, payload length), the payload, and a
// CRC-32C of everything before it. Little-endian, written byte by byte.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/modal_data.hpp"

namespace dynalist::datafile {

struct ComponentDataFile {
  std::vector<solve::ComponentData> components;  // C.D.F. order
};

// The newest layout this program writes. 2 added the M.D.F.'s near-defective blocks; version 1
// files (no blocks, C.D.F. identical) are still read.
inline constexpr std::uint32_t format_version = 2;
inline constexpr std::size_t header_size = 24;      // magic 8 + kind 4 + version 4 + length 8
inline constexpr std::size_t trailer_size = 4;      // CRC-32C
// Largest row/column count of a stored sparse matrix (bounds the column index array a
// crafted file could make the reader allocate: 16 MiB).
inline constexpr std::uint32_t sparse_dimension_limit = 1U << 22;

// Serialisation to/from bytes; decode throws DataFileError(file_label, reason).
// encode refuses (DataFileError("C.D.F."/"M.D.F.", reason)) data that decode would refuse,
// so a run never writes a tape it cannot read back.
std::vector<unsigned char> encode(const ComponentDataFile& cdf);
std::vector<unsigned char> encode(const solve::ModalData& mdf);
ComponentDataFile decode_cdf(const std::vector<unsigned char>& bytes, const std::string& file_label);
solve::ModalData decode_mdf(const std::vector<unsigned char>& bytes, const std::string& file_label);

// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78, init and final xor 0xFFFFFFFF);
// crc32c("123456789") = 0xE3069283.
std::uint32_t crc32c(const unsigned char* data, std::size_t size);
namespace detail {
// The portable table version; crc32c uses the CPU's crc32 instruction when there is one.
std::uint32_t crc32c_bytewise(const unsigned char* data, std::size_t size);
}  // namespace detail

}  // namespace dynalist::datafile
