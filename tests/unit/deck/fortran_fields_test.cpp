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

// The warnings' text, one per line ("t.dat:1:79: warning: ...").
std::string warnings(const Diagnostics& d) {
  std::string out;
  for (const auto& item : d.items()) out += format(item) + "\n";
  return out;
}

std::string punched(std::initializer_list<std::pair<int, std::string>> at) {  // text at 1-based columns
  std::string text(80, ' ');
  for (const auto& [column, what] : at) text.replace(static_cast<std::size_t>(column - 1), what.size(), what);
  return text;
}

TEST(FortranFields, TextOutsideTheFieldsIsAWarningNamingItsColumns) {
  const std::vector<std::string> spring = {"ELEMENT", "N1", "N2", "NR", "NDIR", "SP", "DA", "UPDATE"};
  Diagnostics d;
  // An extra value in columns 56-65 of a spring card: the format skips columns 56-79 (24X).
  auto f = decode_fields(
      card(punched(
          {{1, "    1    1    2    0    2"}, {26, "        17500.0"}, {41, "         1550.0"}, {56, "    2000.0"}})),
      "(5I5,2F15.0,24X,I1)", "t.dat", spring, "spring-damper card", &d);
  EXPECT_DOUBLE_EQ(f[6].value, 1550.0);
  // An update code in column 79 instead of 80 on a wheelset card: not read, so no update.
  f = decode_fields(card(punched({{1, "    3"}, {6, "     4.708"}, {79, "1"}})), "(I5,5F10.0,24X,I1)", "t.dat",
                    {"N", "GAUGE", "RADIUS", "CONE", "CREEP", "VELOCITY", "UPDATE"}, "COMGEN wheelset card", &d);
  EXPECT_EQ(f[6].value, 0.0);
  // Past the last field: a control card reads columns 1-30 only (here a sequence number in 73-80).
  decode_fields(card(punched({{1, "    2    0    0    0    1    0"}, {73, "SP1 0012"}})), "(6I5)", "t.dat", {},
                "COMGEN control card", &d);
  EXPECT_EQ(
      warnings(d),
      "t.dat:1:60: warning: spring-damper card: '2000.0' in columns 60-65 is ignored: columns 56-79 are not read\n"
      "t.dat:1:79: warning: COMGEN wheelset card: '1' in column 79 is ignored: columns 56-79 are not read\n"
      "t.dat:1:73: warning: COMGEN control card: 'SP1 0012' in columns 73-80 is ignored: columns 31-80 are not "
      "read\n");
  // Skipped leading columns (5X) are outside the fields too; a blank card gives nothing.
  Diagnostics e;
  decode_fields(card("xxxxx   42"), "(5X,I5)", "t.dat", {}, "card", &e);
  decode_fields(card(" "), "(5X,I5)", "t.dat", {}, "card", &e);
  EXPECT_EQ(warnings(e), "t.dat:1:1: warning: card: 'xxxxx' in columns 1-5 is ignored: columns 1-5 are not read\n");
}

TEST(FortranFields, BlanksInsideANumberAreAWarningWithThe1976Reading) {
  Diagnostics d;
  // A spring card punched where a SHAKE wheelset card belongs: `    1    2` in the gauge field.
  auto f = decode_fields(card("    1    1    2    0    6"), "(I5,6F10.0)", "t.dat",
                         {"U", "GAUGE", "RADIUS", "CONE", "CREEP", "VELOCITY", "DISTANCE"}, "SHAKE wheelset card", &d);
  EXPECT_EQ(f[1].value, 12.0);
  EXPECT_EQ(f[2].value, 6.0);  // '    0    6': a zero before the blanks, 6 either way
  // A left-justified integer (1976: 10000) and a blank between digits after the point (1976: 1.05).
  f = decode_fields(card("1     1. 5"), "(I5,F5.0)", "t.dat", {"N", "X"}, "card", &d);
  EXPECT_EQ(f[0].value, 1.0);
  EXPECT_DOUBLE_EQ(f[1].value, 1.5);
  // Exponents whose trailing blanks were zeros in 1976: 1E+300, and 1E+3000 beyond the double range.
  decode_fields(card("   1.0E3    1.0E30  "), "(2F10.0)", "t.dat", {"SP", "DA"}, "spring-damper card", &d);
  EXPECT_EQ(
      warnings(d),
      "t.dat:1:10: warning: SHAKE wheelset card: field GAUGE '    1    2' (columns 6-15) has blanks inside the "
      "number: read as 12 (blanks ignored); the 1976 reader read it as 100002 (blanks as zeros)\n"
      "t.dat:1:1: warning: card: field N '1    ' (columns 1-5) has blanks inside the number: read as 1 (blanks "
      "ignored); the 1976 reader read it as 10000 (blanks as zeros)\n"
      "t.dat:1:7: warning: card: field X ' 1. 5' (columns 6-10) has blanks inside the number: read as 1.5 (blanks "
      "ignored); the 1976 reader read it as 1.05 (blanks as zeros)\n"
      "t.dat:1:4: warning: spring-damper card: field SP '   1.0E3  ' (columns 1-10) has blanks inside the number: "
      "read as 1000 (blanks ignored); the 1976 reader read it as 1E+300 (blanks as zeros)\n"
      "t.dat:1:13: warning: spring-damper card: field DA '  1.0E30  ' (columns 11-20) has blanks inside the "
      "number: read as 1E+30 (blanks ignored); the 1976 reader (blanks as zeros) could not read it ('1.0E3000')\n");
  // Blanks that do not change the value say nothing: trailing zeros after a point, a blank in an exponent.
  Diagnostics quiet;
  decode_fields(card(" 1.5      2.5E 3"), "(2F8.0)", "t.dat", {}, "card", &quiet);
  EXPECT_EQ(warnings(quiet), "");
}

TEST(FortranFields, BadFormatsAreProgrammingErrors) {
  EXPECT_THROW(decode_fields(card("1"), "(81I1)", "t.dat"), std::invalid_argument);
  EXPECT_THROW(decode_fields(card("1"), "I5", "t.dat"), std::invalid_argument);
  EXPECT_THROW(decode_fields(card("1"), "(Q5)", "t.dat"), std::invalid_argument);
}

}  // namespace
}  // namespace dynalist::deck
