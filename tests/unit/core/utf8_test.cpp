#include "dynalist/core/utf8.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace dynalist::core {
namespace {

const std::string R = "\xEF\xBF\xBD";  // U+FFFD

TEST(ValidUtf8, ValidTextIsUnchanged) {
  for (const std::string& s : std::vector<std::string>{"", "4-DOF FLEXIBLE CAR", "CAF\xC3\x89 TITLE", "\xE2\x82\xAC 1.5", "\xF0\x9F\x9A\x83",
                              "\xED\x9F\xBF\xEE\x80\x80\xF4\x8F\xBF\xBF", std::string("a\0b", 3)})
    EXPECT_EQ(valid_utf8(s), s);
}

TEST(ValidUtf8, LatinOneBytesBecomeReplacementCharacters) {
  EXPECT_EQ(valid_utf8("CAF\xC9 TITLE"), "CAF" + R + " TITLE");
  EXPECT_EQ(valid_utf8("\xE9t\xE9"), R + "t" + R);
  EXPECT_EQ(valid_utf8("CAF\xC9"), "CAF" + R);  // a lead byte at the end
}

// The worked example of the Unicode Standard, section 3.9 (U+FFFD substitution of maximal
// subparts): 61 F1 80 80 E1 80 C2 62 80 63 80 BF 64 -> a FFFD FFFD FFFD b FFFD c FFFD FFFD d.
TEST(ValidUtf8, MaximalSubpartsAsTheUnicodeStandardsExample) {
  EXPECT_EQ(valid_utf8("\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64"),
            "a" + R + R + R + "b" + R + "c" + R + R + "d");
}

// Table 3-8 of the same section: ill-formed sequences that are not prefixes of any well-formed
// one get a replacement per byte (overlongs, surrogates, above U+10FFFF, C0/C1/F5..FF).
TEST(ValidUtf8, OverlongsSurrogatesAndOutOfRangeAreReplacedBytewise) {
  EXPECT_EQ(valid_utf8("\xC0\xAF"), R + R);                // overlong '/'
  EXPECT_EQ(valid_utf8("\xE0\x80\xAF"), R + R + R);        // overlong, three bytes
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), R + R + R);        // surrogate D800
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), R + R + R + R);  // 110000
  EXPECT_EQ(valid_utf8("\xF5\xFF\xFE"), R + R + R);
  EXPECT_EQ(valid_utf8("\xE2\x82"), R);                    // a truncated euro sign is one
  EXPECT_EQ(valid_utf8("\xE2\x82x"), R + "x");             // and the breaking byte is kept
  EXPECT_EQ(valid_utf8("\xF0\x9F\x9A"), R);
}

TEST(ValidUtf8, OutputIsAlwaysValidAndAFixedPoint) {
  std::string all;
  for (int b = 0; b < 256; ++b)
    for (int c = 0x70; c < 0xC8; c += 3) all += {static_cast<char>(b), static_cast<char>(c)};
  const std::string once = valid_utf8(all);
  EXPECT_EQ(valid_utf8(once), once);
}

}  // namespace
}  // namespace dynalist::core
