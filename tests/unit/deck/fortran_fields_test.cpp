// Fixed-format field decoding: Fortran edit descriptors and the 1976 reader's leniency.
#include <gtest/gtest.h>

#include "dynalist/deck/fortran_fields.hpp"

namespace dynalist::deck {
namespace {

Card card(const std::string& text) {
  Diagnostics d;
  return split_cards(text, "t.dat", d).at(0);
}

TEST(FortranFields, IntegerFieldsRightJustifiedBlankIsZero) {
  const auto f = decode_fields(card("    6    0    1    2    6    3"), "(6I5)", "t.dat");
  ASSERT_EQ(f.size(), 6u);
  const double expected[] = {6, 0, 1, 2, 6, 3};
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(f[k].value, expected[k]);
  const auto b = decode_fields(card("    1"), "(2I5)", "t.dat");
  EXPECT_FALSE(b[0].blank);
  EXPECT_TRUE(b[1].blank);
  EXPECT_EQ(b[1].value, 0.0);
  EXPECT_EQ(b[1].column, 6);
  EXPECT_EQ(b[1].width, 5);
}

TEST(FortranFields, EmbeddedBlanksAreIgnored) {
  const auto f = decode_fields(card(" 1 2 -  3.5 E 2"), "(I5,F10.0)", "t.dat");
  EXPECT_EQ(f[0].value, 12.0);
  EXPECT_DOUBLE_EQ(f[1].value, -350.0);
}

TEST(FortranFields, ImpliedDecimalsAndExponentsWithoutE) {
  FieldText t;
  ASSERT_TRUE(read_real_field("   12345", 2, t));
  EXPECT_DOUBLE_EQ(t.value, 123.45);  // F8.2 without a point: two implied decimals
  ASSERT_TRUE(read_real_field("  1.2345", 2, t));
  EXPECT_DOUBLE_EQ(t.value, 1.2345);  // an explicit point wins
  ASSERT_TRUE(read_real_field("1.5+03", 0, t));
  EXPECT_DOUBLE_EQ(t.value, 1500.0);
  ASSERT_TRUE(read_real_field("2.5-2", 0, t));
  EXPECT_DOUBLE_EQ(t.value, 0.025);
  ASSERT_TRUE(read_real_field("1.75E+04", 0, t));
  EXPECT_DOUBLE_EQ(t.value, 17500.0);
  ASSERT_TRUE(read_real_field("3D7", 0, t));
  EXPECT_DOUBLE_EQ(t.value, 3e7);
  ASSERT_TRUE(read_real_field("5E6", 0, t));
  EXPECT_DOUBLE_EQ(t.value, 5e6);
  ASSERT_TRUE(read_real_field("-.509041", 0, t));
  EXPECT_DOUBLE_EQ(t.value, -0.509041);
  EXPECT_FALSE(read_real_field("SE6", 0, t));
  EXPECT_FALSE(read_real_field("1.5E", 0, t));
  EXPECT_FALSE(read_real_field("1..5", 0, t));
  EXPECT_FALSE(read_integer_field("1.5", t));
  EXPECT_FALSE(read_integer_field("-", t));
}

TEST(FortranFields, SkipsGroupsAndUpdateCodeInColumn80) {
  std::string text(80, ' ');
  text.replace(0, 5, "    1");
  text.replace(5, 10, "       5.0");
  text[79] = '1';
  const auto f = decode_fields(card(text), "(I5,5F10.0,24X,I1)", "t.dat");
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[6].column, 80);
  EXPECT_EQ(f[6].value, 1.0);
  EXPECT_DOUBLE_EQ(f[1].value, 5.0);
  const auto g = decode_fields(card("    1       2.0    3       4.0"), "(2(I5,F10.0))", "t.dat");
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[2].kind, 'I');
  EXPECT_DOUBLE_EQ(g[3].value, 4.0);
  const auto x = decode_fields(card("xxxxx   42"), "(5X,I5)", "t.dat");
  ASSERT_EQ(x.size(), 1u);
  EXPECT_EQ(x[0].value, 42.0);
}

TEST(FortranFields, NonNumericFieldNamesCardFieldAndColumn) {
  try {
    decode_fields(card("    2    1    2    0    6            SE6"), "(5I5,2F15.0,24X,I1)", "sp1.dat",
                  {"ELEMENT", "N1", "N2", "NR", "NDIR", "SP", "DA", "UPDATE"}, "spring-damper card");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "sp1.dat:1:38: error: spring-damper card: field SP is not a number: 'SE6'");
  }
  try {
    decode_fields(card("  1.5"), "(I5)", "t.dat");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.formatted(), "t.dat:1:3: error: card: field 1 is not an integer: '1.5'");
  }
}

TEST(FortranFields, BadFormatsAreProgrammingErrors) {
  EXPECT_THROW(decode_fields(card("1"), "(81I1)", "t.dat"), std::invalid_argument);
  EXPECT_THROW(decode_fields(card("1"), "I5", "t.dat"), std::invalid_argument);
  EXPECT_THROW(decode_fields(card("1"), "(Q5)", "t.dat"), std::invalid_argument);
}

}  // namespace
}  // namespace dynalist::deck
