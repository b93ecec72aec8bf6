#include "dynalist/compare/listing_compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>

#include "support/golden.hpp"

namespace dynalist::compare {
namespace {

using testing::read_file;

std::string source(const std::string& rel) { return read_file(std::string(DYNALIST_SOURCE_DIR) + "/" + rel); }

TEST(ReadNumber, FortranAndTypedForms) {
  struct Case {
    const char* text;
    double value, unit;
    bool whole;
  };
  for (const Case& c : {Case{"1.021E+00", 1.021, 1e-3, false}, Case{".184", 0.184, 1e-3, false},
                        Case{"0.184", 0.184, 1e-3, false}, Case{"1.047-01", 0.1047, 1e-4, false},
                        Case{"1.047D-01", 0.1047, 1e-4, false}, Case{"-3.07758e-03", -3.07758e-3, 1e-8, false},
                        Case{"2542666.", 2542666, 1, false}, Case{"450.0000", 450, 1e-4, false},
                        Case{"23", 23, 1, true}, Case{"-18", -18, 1, true}, Case{"3E7", 3e7, 1e7, false}}) {
    auto n = read_number(c.text);
    ASSERT_TRUE(n) << c.text;
    EXPECT_DOUBLE_EQ(n->value, c.value) << c.text;
    EXPECT_DOUBLE_EQ(n->unit, c.unit) << c.text;
    EXPECT_EQ(n->whole, c.whole) << c.text;
    EXPECT_FALSE(n->bare_zero) << c.text;
  }
  for (const char* zero : {".0", "0.", "0", "-.0"}) {
    auto n = read_number(zero);
    ASSERT_TRUE(n) << zero;
    EXPECT_EQ(n->value, 0.0);
    EXPECT_TRUE(n->bare_zero) << zero;
  }
  EXPECT_FALSE(read_number("0.00000E+00")->bare_zero);  // printed with its precision
  for (const char* not_number : {"R-X", "X-1", "1-2", "1.2.3", "2.5J96366947E+03", "--.0", "E+03", ".", "1.0E", "?"})
    EXPECT_FALSE(read_number(not_number)) << not_number;
}

TEST(CompareListings, ZerosAndPrecision) {
  EXPECT_TRUE(compare_listings(" X = .0\n", " X = 0.00000E+00\n").equal());
  EXPECT_TRUE(compare_listings(" X = 0.00000E+00\n", " X = .0\n").equal());
  EXPECT_FALSE(compare_listings(" X = .0\n", " X = 3.2E-02\n").equal());  // a bare zero is exact
  EXPECT_TRUE(compare_listings(" X = 4.443E+00\n", " X = 4.4430E+00\n").equal());
  EXPECT_TRUE(compare_listings(" X = 4.443E+00\n", " X = 4.4434E+00\n").equal());   // rounds to OLD
  EXPECT_FALSE(compare_listings(" X = 4.443E+00\n", " X = 4.4436E+00\n").equal());  // does not
  EXPECT_FALSE(compare_listings(" X = 4.443E+00\n", " X = 4.444E+00\n").equal());
  Options ulps;
  ulps.ulps = 2;
  EXPECT_TRUE(compare_listings(" X = 4.443E+00\n", " X = 4.445E+00\n", ulps).equal());
  Options digits;
  digits.digits = 2;
  EXPECT_TRUE(compare_listings(" X = 4.443E+00\n", " X = 4.41E+00\n", digits).equal());
  EXPECT_FALSE(compare_listings(" X = 4.443E+00\n", " X = 4.36E+00\n", digits).equal());
  Options rtol;
  rtol.rtol = 1e-6;  // tighter than printed
  EXPECT_FALSE(compare_listings(" X = 4.443E+00\n", " X = 4.4434E+00\n", rtol).equal());
  // Whole numbers (coordinates, counts, phases in degrees) must be equal.
  EXPECT_FALSE(compare_listings(" PRINCIPAL U-COORDINATES = 10, 16, 14\n", " PRINCIPAL U-COORDINATES = 10, 16, 13\n", ulps).equal());
}

TEST(CompareListings, AlignsByHeadingsAndRowLabelsNotLineNumbers) {
  const std::string old_text =
      " THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.\n"
      " ROW    3  5.0E+05\n";
  const std::string new_text =
      " 4-DOF CAR\n\n THE MASS MATRIX (AMASS) LISTED BY ROWS.\n ROW    3  9.9E+09\n\n"
      " THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.\n ---\n ROW    1  1.0\n ROW    3  5.1E+05\n";
  const Result r = compare_listings(old_text, new_text);
  ASSERT_EQ(r.findings.size(), 1u);
  const Finding& f = r.findings[0];
  EXPECT_EQ(f.kind, FindingKind::number);
  EXPECT_EQ(f.old_line, 2);
  EXPECT_EQ(f.new_line, 9);
  EXPECT_EQ(f.section, "THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS");
  EXPECT_EQ(f.place, "ROW 3/column 1");
  EXPECT_EQ(f.old_text, "5.0E+05");
  EXPECT_EQ(f.new_text, "5.1E+05");
  EXPECT_EQ(r.summary.compared, 1);
  // An excerpt leaves NEW's other sections alone; a complete OLD does not.
  Options complete;
  complete.complete = true;
  EXPECT_GE(compare_listings(old_text, new_text, complete).findings.size(), 3u);
  // A heading or row OLD has and NEW lacks is a difference.
  EXPECT_EQ(compare_listings(" THE DAMPING MATRIX\n ROW 1 .0\n", new_text).summary.unmatched_sections, 1);
  EXPECT_EQ(compare_listings(" THE MASS MATRIX (AMASS) LISTED BY ROWS.\n ROW 7 .0\n", new_text).summary.unmatched_rows, 1);
}

TEST(CompareListings, UnreadableTokensAreReportedAndSkipped) {
  const Result r = compare_listings(" TRACE OF MATRIX = (-2.5J96366947E+03, .0)\n 1 --.0 2.0 1.0?\n",
                                    " TRACE OF MATRIX = (-2.063962860E+03, 0.)\n 1 .0 2.0 1.0\n");
  EXPECT_TRUE(r.equal());
  EXPECT_EQ(r.summary.unreadable, 3);
  EXPECT_EQ(r.summary.compared, 2);
  ASSERT_EQ(r.findings.size(), 3u);
  EXPECT_EQ(r.findings[0].kind, FindingKind::unreadable);
  EXPECT_EQ(r.findings[0].old_text, "-2.5J96366947E+03");
  EXPECT_EQ(r.findings[0].old_line, 1);
}

TEST(CompareListings, WrappedMatrixRowsContinueTheirRow) {
  const std::string a = " THE CONSTRAINT MATRIX (G) LISTED BY ROWS.\n ROW 1 1.0 .0\n   .0 -1.0\n ROW 2 .0 1.0\n   .0 .0\n";
  std::string b = a;
  b.replace(b.find("-1.0"), 4, "-2.0");
  const Result r = compare_listings(a, b);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].place, "ROW 1/column 4");
  EXPECT_EQ(r.findings[0].old_line, 3);
}

// A matrix printout as dynalist prints it: the ruler (one number per column, over the column),
// its caption, then the heading and the rows.
const std::string dynalist_damp =
    "\n"
    "                   1          2          3          4\n"
    " --- COLUMN LOCATIONS ---\n"
    "\n"
    " THE DAMPING MATRIX (DAMP) LISTED BY ROWS.\n"
    " -----------------------------------------\n"
    " ROW    1  1.550E+03         .0         .0 -1.550E+03\n"
    " ROW    2         .0  1.333E+04         .0         .0\n";

TEST(CompareListings, ColumnRulersAreLayoutNotRows) {
  Options complete;
  complete.complete = true;
  // Against itself, and against the same printout without its ruler: nothing to report, and
  // the ruler's numbers are not compared.
  const Result self = compare_listings(dynalist_damp, dynalist_damp, complete);
  EXPECT_TRUE(self.findings.empty());
  EXPECT_EQ(self.summary.compared, 8);
  std::string no_ruler = dynalist_damp;
  no_ruler.erase(0, no_ruler.find(" THE DAMPING"));
  EXPECT_TRUE(compare_listings(no_ruler, dynalist_damp, complete).findings.empty());
  EXPECT_TRUE(compare_listings(dynalist_damp, no_ruler, complete).findings.empty());
  // Appendix C's rulers run to 20 whatever the matrix, wrapped after 10, with the caption below
  // or above them and blank lines between: all layout.
  const std::string rows = " THE DAMPING MATRIX (DAMP) LISTED BY ROWS.\n\n ROW 1 1.550E+03 .0 .0 -1.550E+03\n"
                           " ROW 2 .0 1.333E+04 .0 .0\n";
  const std::string ruler = " 1 2 3 4 5 6 7 8 9 10\n 11 12 13 14 15 16 17 18 19 20\n";
  for (const std::string& old_text : {ruler + "\n --- COLUMN LOCATIONS ---\n\n" + rows,
                                      " -- COLUMN LOCATIONS --\n" + ruler + rows}) {
    const Result r = compare_listings(old_text, dynalist_damp, complete);
    EXPECT_TRUE(r.findings.empty()) << old_text;
    EXPECT_EQ(r.summary.compared, 8) << old_text;
  }
  EXPECT_EQ(column_ruler_lines(ruler + "\n --- COLUMN LOCATIONS ---\n\n" + rows).size(), 3u);
  // Whole numbers by a caption that do not count 1, 2, 3, ... are a row, and are compared.
  const std::string coordinates = " THE DEPENDENT SYSTEM P-COORDINATES ARE\n\n    1    2   13   14\n\n";
  std::string changed = coordinates;
  changed.replace(changed.find("13"), 2, "12");
  const Result r = compare_listings(coordinates + dynalist_damp, changed + dynalist_damp);
  ASSERT_EQ(r.findings.size(), 1u);
  EXPECT_EQ(r.findings[0].place, "row 1/column 2");
  EXPECT_EQ(column_ruler_lines(coordinates + dynalist_damp).size(), 2u);
}

TEST(CompareListings, ColumnRulerLinesAsPrinted) {
  const auto lines = column_ruler_lines(dynalist_damp);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].line, 2);
  EXPECT_EQ(lines[0].text, "                   1          2          3          4");
  EXPECT_EQ(lines[1].line, 3);
  EXPECT_EQ(lines[1].text, " --- COLUMN LOCATIONS ---");
  // The golden comparison holds the rulers to their text: a misplaced column number differs.
  std::string moved = dynalist_damp;
  moved.replace(moved.find("  2  "), 5, " 2   ");
  EXPECT_TRUE(compare_listings(dynalist_damp, moved).equal());
  EXPECT_FALSE(testing::compare_listings(dynalist_damp, moved).empty());
  EXPECT_TRUE(testing::compare_listings(dynalist_damp, dynalist_damp).empty());
}

// Sample Problem 1's golden listing, the whole program's output.
const std::string& sample1() {
  static const std::string text = source("tests/regression/golden/sample1.lst");
  return text;
}

TEST(CompareSample1, AgainstItselfNoDifference) {
  Options complete;
  complete.complete = true;
  const Result r = compare_listings(sample1(), sample1(), complete);
  EXPECT_TRUE(r.findings.empty());
  EXPECT_GT(r.summary.compared, 5000);
  EXPECT_EQ(r.summary.compared, r.summary.equal);
  EXPECT_EQ(r.summary.extra_sections + r.summary.extra_rows + r.summary.unreadable, 0);
}

// The eigenvalue table's first row, with its magnitude's last printed digit changed, in a copy
// that also has two lines more above it (so the line numbers differ).
TEST(CompareSample1, OneEigenvalueDigitChangedIsFoundWithBothLines) {
  const std::string row = "       1       -8.15784E-01  -4.36749E+00    4.4430E+00";
  const auto at = sample1().find(row);
  ASSERT_NE(at, std::string::npos);
  const int line = static_cast<int>(std::count(sample1().begin(), sample1().begin() + static_cast<long>(at), '\n')) + 1;
  std::string changed = sample1();
  changed.replace(at + row.size() - 7, 1, "5");  // 4.4430E+00 -> 4.4530E+00
  const auto system = changed.find(" THE FOLLOWING INFORMATION IS FOR THE FINAL SYSTEM");
  changed.insert(system, "\n\f\n");
  Options complete;
  complete.complete = true;
  const Result r = compare_listings(sample1(), changed, complete);
  ASSERT_EQ(r.findings.size(), 1u);
  const Finding& f = r.findings[0];
  EXPECT_EQ(f.kind, FindingKind::number);
  EXPECT_EQ(f.old_line, line);
  EXPECT_EQ(f.new_line, line + 2);
  EXPECT_EQ(f.section, "SYSTEM EIGENVALUES");
  EXPECT_EQ(f.place, "row 1/column 3 (MAGNITUDE)");
  EXPECT_EQ(f.old_text, "4.4430E+00");
  EXPECT_EQ(f.new_text, "4.4530E+00");
  // A change within the printed precision of a coarser OLD is not a difference.
  std::string within = sample1();
  within.replace(at + row.size() - 5, 1, "4");  // 4.4430E+00 -> 4.4434E+00
  std::string coarse = sample1();
  coarse.replace(at + row.size() - 10, 10, " 4.443E+00");
  EXPECT_TRUE(compare_listings(coarse, within).equal());
}

// OLD retyped: blanks changed, leading zeros dropped, D exponents, a missing exponent letter,
// zeros written out, blank lines and page breaks added. Nothing differs.
TEST(CompareSample1, ReformattedCopyNoDifference) {
  std::string typed = sample1();
  typed = std::regex_replace(typed, std::regex("  +"), "   ");
  typed = std::regex_replace(typed, std::regex(" 0\\.([0-9])"), " .$1");
  typed = std::regex_replace(typed, std::regex("([0-9])E([-+][0-9]{2}) "), "$1D$2 ");
  typed = std::regex_replace(typed, std::regex("([0-9])E(-0[1-3])\n"), "$1$2\n");
  typed = std::regex_replace(typed, std::regex(" \\.0 "), " 0.0 ");
  typed = std::regex_replace(typed, std::regex("\n \\*\\*\\*"), "\n\f\n\n ***");
  ASSERT_NE(typed, sample1());
  ASSERT_NE(typed.find(" .184 "), std::string::npos);
  ASSERT_NE(typed.find("D+"), std::string::npos);
  const Result self = compare_listings(sample1(), sample1());
  const Result r = compare_listings(typed, sample1());
  for (const auto& f : r.findings) ADD_FAILURE() << f.old_line << " " << f.new_line << " " << f.section << " " << f.place << " " << f.old_text << " vs " << f.new_text;
  EXPECT_TRUE(r.equal());
  EXPECT_EQ(r.summary.compared, self.summary.compared);
}

// The typed Appendix C excerpt (docs/compare.md): every legible number agrees; the cells typed
// as '?' (illegible in the scan) are the only findings.
TEST(CompareSample1, AppendixCExcerpt) {
  const Result r = compare_listings(source("tests/regression/appendix_c/sample1_excerpt.lst"), sample1());
  for (const auto& f : r.findings)
    if (f.is_difference()) ADD_FAILURE() << f.old_line << " " << f.new_line << " " << f.section << " " << f.place << " " << f.old_text << " vs " << f.new_text;
  EXPECT_TRUE(r.equal());
  EXPECT_EQ(r.summary.unmatched_sections + r.summary.unmatched_rows, 0);
  EXPECT_EQ(r.summary.unreadable, static_cast<long>(r.findings.size()));
  EXPECT_EQ(r.summary.unreadable, 2 * 15 + 3 * 14 + 3);  // real and imaginary parts, principal coordinates, three response cells
  EXPECT_GE(r.summary.compared, 80);
}

}  // namespace
}  // namespace dynalist::compare
