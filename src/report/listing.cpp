#include "dynalist/report/listing.hpp"

#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {
namespace {

constexpr int row_label_width = 9;  // " ROW" and I5: continuation lines and the ruler indent as much

std::string real_cell(double v) { return zero_as_dot0(v, 11, " " + fmt_1pe(v, 10, 3)); }

}  // namespace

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

void Listing::matrix_rows(const std::string& title, Eigen::Index rows, Eigen::Index cols, int field, int per_line,
                          const std::function<std::string(Eigen::Index, Eigen::Index)>& cell) {
  // One loop lays out the ruler and the rows, so a ruler number always sits over its column.
  auto lay_out = [&](std::string first, auto&& text_of) {
    for (Eigen::Index j = 0; j < cols; ++j) {
      if (j > 0 && j % per_line == 0) {
        line(first);
        first = std::string(row_label_width, ' ');
      }
      first += text_of(j);
    }
    line(first);
  };
  if (cols > 0) {
    blank();
    lay_out(std::string(row_label_width, ' '), [&](Eigen::Index j) { return fmt_i(static_cast<long>(j + 1), field); });
    line(" --- COLUMN LOCATIONS ---");
  }
  heading(title);
  for (Eigen::Index i = 0; i < rows; ++i)
    lay_out(" ROW" + fmt_i(static_cast<long>(i + 1), row_label_width - 4), [&](Eigen::Index j) { return cell(i, j); });
}

void Listing::matrix_by_rows(const std::string& title, const Mat& m) {
  matrix_rows(title, m.rows(), m.cols(), 11, 10, [&](Eigen::Index i, Eigen::Index j) { return real_cell(m(i, j)); });
}

void Listing::matrix_by_rows(const std::string& title, const SpMat& m) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = m;  // coeff() searches one row
  matrix_rows(title, m.rows(), m.cols(), 11, 10,
              [&](Eigen::Index i, Eigen::Index j) { return real_cell(by_rows.coeff(i, j)); });
}

void Listing::complex_matrix_by_rows(const std::string& title, const CMat& m) {
  matrix_rows(title, m.rows(), m.cols(), 25, 4, [&](Eigen::Index i, Eigen::Index j) {
    return "  (" + fmt_1pe(m(i, j).real(), 10, 3) + "," + fmt_1pe(m(i, j).imag(), 10, 3) + ")";
  });
}

}  // namespace dynalist::report
