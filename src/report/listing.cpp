#include "dynalist/report/listing.hpp"

#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {

void Listing::line(const std::string& text) {
  // Trailing blanks are never significant in the listing.
  auto end = text.find_last_not_of(' ');
  out_ << (end == std::string::npos ? std::string() : text.substr(0, end + 1)) << '\n';
}

void Listing::blank(int n) {
  for (int i = 0; i < n; ++i) out_ << '\n';
}

void Listing::heading(const std::string& title) {
  blank();
  line(" " + title);
  line(" " + std::string(title.size(), '-'));
}

void Listing::matrix_by_rows(const std::string& title, const Mat& m) {
  heading(title);
  constexpr int per_line = 10;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::string row = " ROW" + fmt_i(static_cast<long>(i + 1), 5);
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (j > 0 && j % per_line == 0) {
        line(row);
        row = std::string(9, ' ');
      }
      double v = m(i, j);
      row += v == 0.0 ? pad_left(".0", 11) : " " + fmt_1pe(v, 10, 3);
    }
    line(row);
  }
}

void Listing::complex_matrix_by_rows(const std::string& title, const CMat& m) {
  heading(title);
  constexpr int per_line = 4;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::string row = " ROW" + fmt_i(static_cast<long>(i + 1), 5);
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      if (j > 0 && j % per_line == 0) {
        line(row);
        row = std::string(9, ' ');
      }
      row += "  (" + fmt_1pe(m(i, j).real(), 10, 3) + "," + fmt_1pe(m(i, j).imag(), 10, 3) + ")";
    }
    line(row);
  }
}

}  // namespace dynalist::report
