// Paranoid decoding: every truncation, every flipped byte, foreign files, wrong
// kind, future versions and lying counts are refused with a DataFileError,
// never a crash.
#include <gtest/gtest.h>

#include "sample_data.hpp"

namespace dynalist::datafile {
namespace {

using testing::refusal;
using testing::reseal;
using testing::sample_cdf;
using testing::sample_mdf;

using Bytes = std::vector<unsigned char>;

std::string cdf_refusal(const Bytes& b) {
  return refusal([&] { (void)decode_cdf(b, "TAPE10"); });
}
std::string mdf_refusal(const Bytes& b) {
  return refusal([&] { (void)decode_mdf(b, "TAPE12"); });
}

TEST(DecodeRefusals, ErrorNamesTheFile) {
  try {
    (void)decode_cdf(Bytes{'x'}, "tapes/TAPE10");
    FAIL() << "accepted a foreign file";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "tapes/TAPE10");
    EXPECT_EQ(e.formatted(), "tapes/TAPE10: error: not a dynalist data file (bad magic)");
  }
}

TEST(DecodeRefusals, ForeignFile) {
  const std::string text = "$COMPS NU=2,NCON=1,NFREE=0,$END\n";
  EXPECT_EQ(cdf_refusal(Bytes(text.begin(), text.end())), "not a dynalist data file (bad magic)");
  EXPECT_EQ(cdf_refusal(Bytes{}), "empty file (expected a C.D.F.)");
}

TEST(DecodeRefusals, WrongKind) {
  EXPECT_EQ(cdf_refusal(encode(sample_mdf())), "is an M.D.F., expected a C.D.F.");
  EXPECT_EQ(mdf_refusal(encode(sample_cdf())), "is a C.D.F., expected an M.D.F.");
  Bytes b = encode(sample_cdf());
  b[8] = 'X';
  EXPECT_EQ(cdf_refusal(b), "unknown data file kind (neither a C.D.F. nor an M.D.F.)");
}

TEST(DecodeRefusals, FutureAndZeroVersion) {
  Bytes b = encode(sample_cdf());
  testing::put_u32(b, 12, 7);
  reseal(b);
  EXPECT_EQ(cdf_refusal(b), "format version 7 is newer than this program (2)");
  testing::put_u32(b, 12, 0);
  reseal(b);
  EXPECT_EQ(cdf_refusal(b), "format version 0 is not valid");
}

TEST(DecodeRefusals, TruncatedAndTrailingBytes) {
  const Bytes b = encode(sample_cdf());
  const Bytes cut(b.begin(), b.begin() + 1000 < b.end() ? b.begin() + 1000 : b.end() - 1);
  EXPECT_EQ(cdf_refusal(cut),
            "truncated: expected " + std::to_string(b.size()) + " bytes, found " + std::to_string(cut.size()));
  EXPECT_EQ(cdf_refusal(Bytes(b.begin(), b.begin() + 20)), "truncated: expected at least 28 bytes, found 20");
  Bytes longer = b;
  longer.push_back(0);
  EXPECT_EQ(cdf_refusal(longer),
            "trailing bytes: expected " + std::to_string(b.size()) + " bytes, found " + std::to_string(longer.size()));
}

TEST(DecodeRefusals, ChecksumMismatch) {
  Bytes b = encode(sample_mdf());
  b[header_size + 5] ^= 0x01;  // inside the title
  EXPECT_EQ(mdf_refusal(b), "checksum mismatch (file corrupt)");
}

TEST(DecodeRefusals, EveryTruncationIsRefused) {
  for (const Bytes& full : {encode(sample_cdf()), encode(sample_mdf())}) {
    const bool is_cdf = full[8] == 'C';
    for (std::size_t len = 0; len < full.size(); ++len) {
      const Bytes cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(len));
      const std::string why = is_cdf ? cdf_refusal(cut) : mdf_refusal(cut);
      ASSERT_FALSE(why.empty()) << "accepted a file cut to " << len << " of " << full.size() << " bytes";
      if (len >= 8) {
        EXPECT_EQ(why.rfind("truncated: ", 0), 0U) << len << ": " << why;
      }
    }
  }
}

// Every single-byte change (xor 0xFF, and +1) is refused; inside header fields
// that are checked before the checksum the reason differs, everywhere else it
// is the checksum.
TEST(DecodeRefusals, EveryFlippedByteIsRefused) {
  for (const Bytes& full : {encode(sample_cdf()), encode(sample_mdf())}) {
    const bool is_cdf = full[8] == 'C';
    for (std::size_t i = 0; i < full.size(); ++i)
      for (int change = 0; change < 2; ++change) {
        Bytes b = full;
        b[i] = static_cast<unsigned char>(change == 0 ? b[i] ^ 0xFF : b[i] + 1);
        const std::string why = is_cdf ? cdf_refusal(b) : mdf_refusal(b);
        ASSERT_FALSE(why.empty()) << "accepted a change of byte " << i;
        if (i >= header_size) {
          EXPECT_EQ(why, "checksum mismatch (file corrupt)") << "byte " << i;
        }
      }
  }
}

// Past the checksum, the payload checks alone must hold: change every payload
// byte and reseal. The result is refused, or decodes to data that re-encodes to
// exactly those bytes (a changed number is then a legitimately different file,
// not a misreading).
TEST(DecodeRefusals, ResealedMutationsAreRefusedOrCanonical) {
  int refused = 0, accepted = 0;
  for (const Bytes& full : {encode(sample_cdf()), encode(sample_mdf())}) {
    const bool is_cdf = full[8] == 'C';
    for (std::size_t i = header_size; i + trailer_size < full.size(); ++i)
      for (unsigned char v : {static_cast<unsigned char>(full[i] ^ 0xFF), static_cast<unsigned char>(full[i] + 1),
                              static_cast<unsigned char>(0x7F), static_cast<unsigned char>(0xFF)}) {
        Bytes b = full;
        b[i] = v;
        reseal(b);
        try {
          const Bytes again = is_cdf ? encode(decode_cdf(b, "TAPE10")) : encode(decode_mdf(b, "TAPE12"));
          ASSERT_EQ(again, b) << "byte " << i << " = " << int(v) << " decoded to something else";
          ++accepted;
        } catch (const DataFileError&) {
          ++refused;
        }
      }
  }
  EXPECT_GT(refused, 100);
  EXPECT_GT(accepted, 100);  // most value bytes are just other numbers
}

TEST(DecodeRefusals, LyingCountsAreRefusedBeforeAllocating) {
  Bytes b = encode(sample_cdf());
  testing::put_u32(b, header_size, 0xFFFFFFFFU);  // component count
  reseal(b);
  EXPECT_EQ(cdf_refusal(b), "component count 4294967295 exceeds what the file can hold");

  b = encode(sample_cdf());
  const std::size_t mass_rows = header_size + 4 + 8 + 12;  // count, name, NU/NCON/NFREE
  testing::put_u32(b, mass_rows, 0xFFFFFFFFU);
  testing::put_u32(b, mass_rows + 4, 0xFFFFFFFFU);
  reseal(b);
  EXPECT_NE(cdf_refusal(b).find("claims 4294967295 x 4294967295 entries"), std::string::npos) << cdf_refusal(b);

  // An empty sparse matrix with a lying column count would still allocate its
  // column index.
  const solve::ModalData mdf = sample_mdf();
  const std::size_t phi_cols =
      header_size + 1 + 4 + mdf.title.size() + (4 + 2 * 8) + 4 + (4 + 2 * 16) + (8 + 6 * 16) + (8 + 6 * 16) + 1 + 4;
  b = encode(mdf);
  ASSERT_EQ(b[phi_cols], 4);  // NCTOTS
  testing::put_u32(b, phi_cols, 0xFFFFFFFFU);
  reseal(b);
  EXPECT_EQ(mdf_refusal(b), "PHI is 3 x 4294967295, larger than the limit of 4194304");
  testing::put_u32(b, phi_cols, 1000);
  reseal(b);
  EXPECT_EQ(mdf_refusal(b), "beta is 4 x 2, expected 1000 x 2");

  b = encode(sample_mdf());
  testing::put_u32(b, header_size + 1, 0x7FFFFFFFU);  // title length
  reseal(b);
  EXPECT_EQ(mdf_refusal(b).rfind("payload ends inside title", 0), 0U) << mdf_refusal(b);
}

// The blocks section (version 2) is checked like the rest: a mode named twice
// or out of range, or a block matrix of the wrong size, is refused with the
// block's number.
TEST(DecodeRefusals, NearDefectiveBlocksAreChecked) {
  solve::ModalData mdf = sample_mdf();
  mdf.blocks[0].modes = {1, 1};
  EXPECT_THROW((void)encode(mdf), DataFileError);  // never written
  const Bytes good = encode(sample_mdf());
  // The block's first mode index sits right after the block count and its size
  // (two u32).
  const std::size_t blocks_at =
      good.size() - trailer_size - (4 + 4 + 2 * 4 + (8 + 4 * 16) + (8 + 6 * 16) + (8 + 6 * 16) + 8);
  ASSERT_EQ(good[blocks_at], 1);  // one block
  Bytes b = good;
  testing::put_u32(b, blocks_at + 8, 1);  // modes {1, 1}
  reseal(b);
  EXPECT_EQ(mdf_refusal(b), "block 1 names mode 2 out of order, twice or outside 1..2");
  b = good;
  testing::put_u32(b, blocks_at + 12, 7);  // modes {0, 7}
  reseal(b);
  EXPECT_EQ(mdf_refusal(b), "block 1 names mode 8 out of order, twice or outside 1..2");
  b = good;
  testing::put_u32(b, blocks_at + 4, 3);  // three modes of two
  reseal(b);
  EXPECT_EQ(mdf_refusal(b), "block 1 has 3 modes, expected 1 to NCOLT = 2");
  b = good;
  testing::put_u32(b, blocks_at + 16, 1);  // a 1 x 2 block matrix
  reseal(b);
  EXPECT_EQ(mdf_refusal(b).rfind("block 1 matrix is 1 x 2, expected 2 x 2", 0), 0U) << mdf_refusal(b);
}

// A version 1 M.D.F. (written before the blocks existed) still reads, with no
// blocks.
TEST(DecodeRefusals, VersionOneModalFileHasNoBlocks) {
  solve::ModalData mdf = sample_mdf();
  mdf.blocks.clear();
  Bytes b = encode(mdf);
  b.erase(b.end() - static_cast<std::ptrdiff_t>(trailer_size) - 4,
          b.end() - static_cast<std::ptrdiff_t>(trailer_size));  // the block count
  testing::put_u32(b, 12, 1);
  testing::put_u32(b, 16, static_cast<std::uint32_t>(b.size() - header_size - trailer_size));
  reseal(b);
  const solve::ModalData back = decode_mdf(b, "TAPE12");
  testing::expect_bit_equal(back, mdf);
  // The same bytes claiming version 2 lack the block count.
  testing::put_u32(b, 12, 2);
  reseal(b);
  EXPECT_EQ(mdf_refusal(b).rfind("payload ends inside block count", 0), 0U) << mdf_refusal(b);
}

TEST(DecodeRefusals, InconsistentDimensionsAreNamed) {
  Bytes b = encode(sample_cdf());
  testing::put_u32(b, header_size + 4 + 8 + 8, 5);  // component 1 NFREE 0 -> 5
  reseal(b);
  EXPECT_EQ(cdf_refusal(b), "component 1 (1.00): the mass matrix is 1 x 1, expected 6 x 6");
}

}  // namespace
}  // namespace dynalist::datafile
