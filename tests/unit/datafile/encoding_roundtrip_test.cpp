// Round trips are bit-exact, and the byte layout is the documented one.
#include <gtest/gtest.h>

#include <random>

#include "sample_data.hpp"

namespace dynalist::datafile {
namespace {

using testing::expect_bit_equal;
using testing::sample_cdf;
using testing::sample_mdf;

TEST(Crc32c, MatchesTheStandardCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32c(reinterpret_cast<const unsigned char*>(s.data()), s.size()), 0xE3069283U);
  EXPECT_EQ(crc32c(nullptr, 0), 0U);
}

// The crc32 instruction path (when the CPU has SSE 4.2) and the table agree on every length and
// alignment: whole 8-byte words, the tail bytes, odd starts.
TEST(Crc32c, InstructionAndTableAgree) {
  std::mt19937 gen(7);
  std::vector<unsigned char> bytes(5000);
  for (auto& b : bytes) b = static_cast<unsigned char>(gen());
  for (std::size_t start : {0u, 1u, 3u, 7u})
    for (std::size_t size : {0u, 1u, 7u, 8u, 9u, 15u, 16u, 17u, 63u, 64u, 100u, 4000u}) {
      const unsigned char* p = bytes.data() + start;
      EXPECT_EQ(crc32c(p, size), detail::crc32c_bytewise(p, size)) << start << " " << size;
    }
  const std::string s = "123456789";
  EXPECT_EQ(detail::crc32c_bytewise(reinterpret_cast<const unsigned char*>(s.data()), s.size()), 0xE3069283U);
}

TEST(CdfEncoding, TwoComponentsRoundTripBitExact) {
  const ComponentDataFile cdf = sample_cdf();
  const auto bytes = encode(cdf);
  const ComponentDataFile back = decode_cdf(bytes, "TAPE10");
  expect_bit_equal(cdf, back);
  EXPECT_EQ(encode(back), bytes);  // one canonical byte form
  EXPECT_TRUE(std::signbit(back.components[0].model.damping(0, 0)));
}

TEST(CdfEncoding, EmptyFileRoundTrips) {
  const auto bytes = encode(ComponentDataFile{});
  EXPECT_EQ(bytes.size(), header_size + 4 + trailer_size);  // the component count only
  EXPECT_TRUE(decode_cdf(bytes, "TAPE10").components.empty());
}

TEST(CdfEncoding, HeaderIsLittleEndianAsDocumented) {
  const auto bytes = encode(sample_cdf());
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), "DYNALIST");
  EXPECT_EQ(std::string(bytes.begin() + 8, bytes.begin() + 12), std::string("CDF\0", 4));
  EXPECT_EQ(bytes[12], 2);  // version 2, least significant byte first
  EXPECT_EQ(bytes[13] | bytes[14] | bytes[15], 0);
  std::uint64_t length = 0;
  for (int i = 7; i >= 0; --i) length = length << 8 | bytes[16 + static_cast<std::size_t>(i)];
  EXPECT_EQ(length, bytes.size() - header_size - trailer_size);
  EXPECT_EQ(bytes[24], 2);  // component count
  // Component 1's name 1.0 = 0x3FF0000000000000, little-endian.
  EXPECT_EQ(bytes[28 + 6], 0xF0);
  EXPECT_EQ(bytes[28 + 7], 0x3F);
  const std::uint32_t crc = crc32c(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(bytes[bytes.size() - 4 + static_cast<std::size_t>(i)], (crc >> (8 * i)) & 0xFF);
}

TEST(MdfEncoding, SystemWithSparseMatricesRoundTripsBitExact) {
  const solve::ModalData mdf = sample_mdf();
  const auto bytes = encode(mdf);
  EXPECT_EQ(std::string(bytes.begin() + 8, bytes.begin() + 12), std::string("MDF\0", 4));
  const solve::ModalData back = decode_mdf(bytes, "TAPE12");
  expect_bit_equal(mdf, back);
  EXPECT_EQ(back.beta.nonZeros(), 4);  // the explicit zero is kept
  EXPECT_EQ(encode(back), bytes);
}

// The M.D.F. is sealed in the buffer its payload is written to: the header's length and the
// trailing CRC-32C are still those of the finished file.
TEST(MdfEncoding, SealedInPlaceWithTheDocumentedHeader) {
  const auto bytes = encode(sample_mdf());
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 8), "DYNALIST");
  EXPECT_EQ(bytes[12], 2);
  std::uint64_t length = 0;
  for (int i = 7; i >= 0; --i) length = length << 8 | bytes[16 + static_cast<std::size_t>(i)];
  EXPECT_EQ(length, bytes.size() - header_size - trailer_size);
  const std::uint32_t crc = crc32c(bytes.data(), bytes.size() - 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(bytes[bytes.size() - 4 + static_cast<std::size_t>(i)], (crc >> (8 * i)) & 0xFF);
}

TEST(MdfEncoding, SingleComponentWithoutAssembledBlockRoundTrips) {
  solve::ModalData mdf = sample_mdf();
  mdf.system = false;
  mdf.component_names = {2.0};
  mdf.phi = mdf.beta = mdf.mass = mdf.damping = mdf.stiffness = SpMat();
  expect_bit_equal(mdf, decode_mdf(encode(mdf), "TAPE12"));
  EXPECT_NO_THROW(decode_mdf(encode(solve::ModalData{}), "TAPE12"));
}

TEST(Encoding, RefusesToWriteWhatItCouldNotRead) {
  ComponentDataFile cdf = sample_cdf();
  cdf.components[1].model.mass = Mat::Zero(2, 3);
  EXPECT_EQ(testing::refusal([&] { (void)encode(cdf); }),
            "cannot write: component 2 (2.00): the mass matrix is 2 x 3, expected 3 x 3");

  cdf = sample_cdf();
  cdf.components[1].model.name = 1.0;
  EXPECT_EQ(testing::refusal([&] { (void)encode(cdf); }), "cannot write: component name 1.00 appears twice");

  cdf = sample_cdf();
  cdf.components[1].modes.right(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(testing::refusal([&] { (void)encode(cdf); }).find("non-finite"), std::string::npos);

  solve::ModalData mdf = sample_mdf();
  mdf.beta = testing::sparse_from(3, 2, {});
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }), "cannot write: beta is 3 x 2, expected 4 x 2");

  // The read-back check copies no dense matrix, but checks every entry of each, where it lies.
  mdf = sample_mdf();
  mdf.u_vectors(2, 1) = cplx(0, std::numeric_limits<double>::infinity());
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }), "cannot write: non-finite value in u-vectors");
  mdf = sample_mdf();
  mdf.force_projection(mdf.force_projection.rows() - 1, mdf.force_projection.cols() - 1) =
      cplx(std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }), "cannot write: non-finite value in force projection");
  mdf = sample_mdf();
  mdf.blocks[0].u_basis(0, 0) = cplx(-std::numeric_limits<double>::infinity(), 0);
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }), "cannot write: non-finite value in block 1 u-basis");
  mdf = sample_mdf();
  mdf.force_projection = CMat::Zero(3, 3);
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }),
            "cannot write: the force projection is 3 x 3, expected 2 x 3");
  mdf = sample_mdf();
  mdf.blocks[0].projection = CMat::Zero(2, 2);
  EXPECT_EQ(testing::refusal([&] { (void)encode(mdf); }),
            "cannot write: block 1 projection is 2 x 2, expected 2 x 3");
}

}  // namespace
}  // namespace dynalist::datafile
