// Matrix printouts: the column-location ruler over the columns, wrapped as the rows wrap.
#include "dynalist/report/listing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "support/golden.hpp"

namespace dynalist::report {
namespace {

using testing::text_lines;

// The numbers of a ruler line with the column just past each one's last digit.
std::vector<std::pair<int, std::size_t>> numbers_and_ends(const std::string& line) {
  std::vector<std::pair<int, std::size_t>> out;
  for (std::size_t p = line.find_first_not_of(' '); p != std::string::npos; p = line.find_first_not_of(' ', p)) {
    const std::size_t e = std::min(line.find(' ', p), line.size());
    out.emplace_back(std::stoi(line.substr(p, e - p)), e);
    p = e;
  }
  return out;
}

std::string e_text(double v) {  // 1PE10.3 of a value with no rounding question, as printf has it
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3E", v);
  return buf;
}

// A rows x cols matrix whose entry (i, j) is j + 1 + i / 1000: each column's values tell its number.
Mat numbered(int rows, int cols) {
  Mat m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = j + 1 + i / 1000.0;
  return m;
}

// Checks the printout of numbered(rows, cols): `lines_per_row` ruler lines ending in the
// caption, the heading, then each row over as many lines; every ruler number ends where the
// values of its column end on the row line of the same wrap.
void expect_ruler_over_columns(int rows, int cols, std::size_t lines_per_row) {
  std::ostringstream os;
  Listing out(os);
  out.matrix_by_rows("THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.", numbered(rows, cols));
  const auto lines = text_lines(os.str());
  ASSERT_EQ(lines.size(), 1 + lines_per_row + 1 + 3 + rows * lines_per_row) << os.str();
  EXPECT_EQ(lines[0], "");
  EXPECT_EQ(lines[lines_per_row + 1], " --- COLUMN LOCATIONS ---");
  EXPECT_EQ(lines[lines_per_row + 2], "");
  EXPECT_EQ(lines[lines_per_row + 3], " THE STIFFNESS MATRIX (STIFF) LISTED BY ROWS.");
  const std::size_t first_row = lines_per_row + 5;
  int column = 0;
  for (std::size_t w = 0; w < lines_per_row; ++w) {
    const std::string& ruler = lines[1 + w];
    const auto numbers = numbers_and_ends(ruler);
    ASSERT_FALSE(numbers.empty()) << ruler;
    for (const auto& [number, end] : numbers) {
      EXPECT_EQ(number, ++column) << ruler;
      for (int i = 0; i < rows; ++i) {
        const std::string& row = lines[first_row + i * lines_per_row + w];
        const std::string value = e_text(number + i / 1000.0);
        ASSERT_GE(end, value.size() + 1);
        EXPECT_EQ(row.substr(end - value.size() - 1, value.size() + 1), " " + value) << "column " << number << "\n" << row;
      }
    }
    // Nothing printed past the last column's number.
    for (int i = 0; i < rows; ++i) EXPECT_EQ(lines[first_row + i * lines_per_row + w].size(), ruler.size());
  }
  EXPECT_EQ(column, cols);
  EXPECT_EQ(lines[first_row].substr(0, 9), " ROW    1");
}

TEST(MatrixRuler, NarrowerThanOneLine) { expect_ruler_over_columns(3, 4, 1); }

TEST(MatrixRuler, ExactlyOneLine) { expect_ruler_over_columns(2, 10, 1); }

TEST(MatrixRuler, WrapsAsTheRowsDo) {
  expect_ruler_over_columns(4, 23, 3);  // the system G of Sample Problem 1: 10 + 10 + 3
  expect_ruler_over_columns(1, 11, 2);
}

TEST(MatrixRuler, WrappedLayoutAsPrinted) {
  std::ostringstream os;
  Listing out(os);
  Mat g = Mat::Zero(1, 23);
  g(0, 0) = 1;
  g(0, 11) = -1;
  out.matrix_by_rows("THE CONSTRAINT MATRIX (G) LISTED BY ROWS.", g);
  const std::string zero = "         .0", indent = "         ";
  auto zeros = [&](int n) {
    std::string z;
    for (int k = 0; k < n; ++k) z += zero;
    return z;
  };
  EXPECT_EQ(os.str(),
            "\n"
            "                   1          2          3          4          5          6          7          8          9         10\n"
            "                  11         12         13         14         15         16         17         18         19         20\n"
            "                  21         22         23\n"
            " --- COLUMN LOCATIONS ---\n"
            "\n"
            " THE CONSTRAINT MATRIX (G) LISTED BY ROWS.\n"
            " -----------------------------------------\n"
            " ROW    1  1.000E+00" + zeros(9) + "\n" +
            indent + zero + " -1.000E+00" + zeros(8) + "\n" +
            indent + zeros(3) + "\n");
}

TEST(MatrixRuler, SparseAndDenseAlike) {
  const Mat m = numbered(3, 12);
  std::ostringstream dense_text, sparse_text;
  Listing dense(dense_text), sparse(sparse_text);
  dense.matrix_by_rows("G", m);
  sparse.matrix_by_rows("G", SpMat(m.sparseView()));
  EXPECT_EQ(dense_text.str(), sparse_text.str());
}

TEST(MatrixRuler, ComplexColumnsFourToALine) {
  CMat m(2, 5);
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 5; ++j) m(i, j) = {j + 1.0, -(j + 1.0) - i / 1000.0};
  std::ostringstream os;
  Listing out(os);
  out.complex_matrix_by_rows("THE PARTIALLY DIAGONALIZED DYNAMIC MATRIX LISTED BY ROWS.", m);
  const auto lines = text_lines(os.str());
  ASSERT_EQ(lines.size(), 1 + 2 + 1 + 3 + 2 * 2u) << os.str();
  EXPECT_EQ(lines[3], " --- COLUMN LOCATIONS ---");
  int column = 0;
  for (std::size_t w = 0; w < 2; ++w) {
    for (const auto& [number, end] : numbers_and_ends(lines[1 + w])) {
      EXPECT_EQ(number, ++column);
      for (int i = 0; i < 2; ++i) {  // the number ends under the closing parenthesis
        const std::string cell = "( " + e_text(number) + "," + e_text(-number - i / 1000.0) + ")";
        const std::string& row = lines[7 + 2 * i + w];
        ASSERT_GE(end, cell.size());
        EXPECT_EQ(row.substr(end - cell.size(), cell.size()), cell) << row;
      }
    }
  }
  EXPECT_EQ(column, 5);
}

TEST(MatrixRuler, NoColumnsNoRuler) {
  std::ostringstream os;
  Listing out(os);
  out.matrix_by_rows("THE MATRIX RELATING THE PHYSICAL COORDINATES TO THE DYNAMIC COORDINATES (MATRIX PHI).", Mat(2, 0));
  EXPECT_EQ(os.str().find("COLUMN LOCATIONS"), std::string::npos);
  EXPECT_NE(os.str().find(" ROW    2\n"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::report
