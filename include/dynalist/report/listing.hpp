// The printed listing: a line sink plus page/heading helpers shared by every segment's printer.
// Printers only format; they never compute results.
#pragma once
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::report {

// START print flags (Section 3.3) every printer honours.
struct PrintFlags {
  int ifout = 0;   // intermediate results
  int imatx = 0;   // suppress matrices and COMGEN data
  int ialt = 0;    // every other eigenvector
  int inovec = 0;  // no eigenvectors
};

class Listing {
 public:
  explicit Listing(std::ostream& out) : out_(out) {}
  void line(const std::string& text = "");
  void blank(int n = 1);
  void heading(const std::string& title);  // blank line, title, dashes underneath
  // "THE MASS MATRIX (AMASS) LISTED BY ROWS." with ROW i and 1PE10.3 columns, ten per line,
  // under its column-location ruler (matrix_rows).
  void matrix_by_rows(const std::string& title, const Mat& m);
  void matrix_by_rows(const std::string& title, const SpMat& m);
  // The same with (1PE10.3,1PE10.3) columns, four per line.
  void complex_matrix_by_rows(const std::string& title, const CMat& m);
  std::ostream& stream() { return out_; }

 private:
  // Every matrix printout: the "--- COLUMN LOCATIONS ---" ruler (each column's number
  // right-justified at the end of that column's field, wrapped after per_line columns as the
  // rows are), the heading, then "ROW i" and the cells, each exactly `field` characters wide.
  void matrix_rows(const std::string& title, Eigen::Index rows, Eigen::Index cols, int field, int per_line,
                   const std::function<std::string(Eigen::Index, Eigen::Index)>& cell);
  std::ostream& out_;
};

}  // namespace dynalist::report
