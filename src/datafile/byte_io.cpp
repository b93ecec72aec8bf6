#include "byte_io.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"

namespace dynalist::datafile::detail {

std::string dims(long rows, long cols) { return std::to_string(rows) + " x " + std::to_string(cols); }

void ByteWriter::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void ByteWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.push_back(static_cast<unsigned char>(v >> (8 * i)));
}
void ByteWriter::f64(double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);  // IEEE 754 binary64 bit pattern, bit-exact
  u64(bits);
}
void ByteWriter::raw(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  out_.insert(out_.end(), p, p + size);
}
void ByteWriter::size(std::size_t n) {
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw DataFileError("data file", "cannot write a dimension of " + std::to_string(n) + " (limit 2^32 - 1)");
  u32(static_cast<std::uint32_t>(n));
}
void ByteWriter::string(const std::string& s) {
  size(s.size());
  raw(s.data(), s.size());
}
void ByteWriter::matrix(const Mat& m) {
  size(static_cast<std::size_t>(m.rows()));
  size(static_cast<std::size_t>(m.cols()));
  doubles_of(m.data(), static_cast<std::size_t>(m.size()));
}
void ByteWriter::cmatrix(const CMat& m) {
  size(static_cast<std::size_t>(m.rows()));
  size(static_cast<std::size_t>(m.cols()));
  doubles_of(reinterpret_cast<const double*>(m.data()), 2 * static_cast<std::size_t>(m.size()));
}
void ByteWriter::cvector(const CVec& v) {
  size(static_cast<std::size_t>(v.size()));
  doubles_of(reinterpret_cast<const double*>(v.data()), 2 * static_cast<std::size_t>(v.size()));
}
// Column-major storage, a complex entry as (re, im): the file's order. On a little-endian host the
// stored bytes are the file's bytes, copied at once (an M.D.F. of a long train is tens of megabytes).
void ByteWriter::doubles_of(const double* v, std::size_t count) {
  if constexpr (std::endian::native == std::endian::little) {
    raw(v, count * sizeof(double));
  } else {
    for (std::size_t k = 0; k < count; ++k) f64(v[k]);
  }
}
void ByteWriter::doubles(const std::vector<double>& v) {
  size(v.size());
  for (double x : v) f64(x);
}
void ByteWriter::sparse(const SpMat& m) {
  size(static_cast<std::size_t>(m.rows()));
  size(static_cast<std::size_t>(m.cols()));
  u64(static_cast<std::uint64_t>(m.nonZeros()));
  // Column-major, rows ascending within a column: the order decode insists on.
  for (Eigen::Index j = 0; j < m.outerSize(); ++j)
    for (SpMat::InnerIterator it(m, j); it; ++it) {
      u32(static_cast<std::uint32_t>(it.row()));
      u32(static_cast<std::uint32_t>(it.col()));
      f64(it.value());
    }
}

void ByteReader::fail(const std::string& reason) const { throw DataFileError(label_, reason); }

void ByteReader::need(std::size_t n, const char* what) {
  if (n > remaining())
    fail(std::string("payload ends inside ") + what + " at byte " + std::to_string(pos_));
}

void ByteReader::need_elements(std::uint64_t rows, std::uint64_t cols, std::size_t elem_size,
                               const std::string& what) {
  // rows, cols < 2^32 so rows * cols cannot overflow; divide instead of multiplying by elem_size.
  const std::uint64_t elements = rows * cols;
  if (elements > remaining() / elem_size)
    fail(what + " claims " + dims(static_cast<long>(rows), static_cast<long>(cols)) +
         " entries but only " + std::to_string(remaining()) + " bytes remain");
}

std::uint8_t ByteReader::u8(const char* what) {
  need(1, what);
  return data_[pos_++];
}
std::uint32_t ByteReader::u32(const char* what) {
  need(4, what);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(data_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += 4;
  return v;
}
std::uint64_t ByteReader::u64(const char* what) {
  need(8, what);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(data_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += 8;
  return v;
}
int ByteReader::i32(const char* what) {
  const std::uint32_t u = u32(what);
  std::int32_t s = 0;
  std::memcpy(&s, &u, sizeof s);
  return s;
}
int ByteReader::count(const char* what) {
  const int n = i32(what);
  if (n < 0) fail(std::string("negative ") + what + " (" + std::to_string(n) + ")");
  return n;
}
// count doubles into v (a complex entry is two, re then im), as many f64 reads would: the bytes
// must be there (the caller has checked) and every value finite.
void ByteReader::finite_doubles(double* v, std::size_t count, const std::string& what) {
  if constexpr (std::endian::native == std::endian::little) {
    need(count * sizeof(double), what.c_str());
    if (v) {
      if (count > 0) std::memcpy(v, data_ + pos_, count * sizeof(double));
      for (std::size_t k = 0; k < count; ++k)
        if (!std::isfinite(v[k])) fail("non-finite value in " + what);
    } else {
      for (std::size_t k = 0; k < count; ++k) {
        double x = 0;
        std::memcpy(&x, data_ + pos_ + k * sizeof(double), sizeof x);
        if (!std::isfinite(x)) fail("non-finite value in " + what);
      }
    }
    pos_ += count * sizeof(double);
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      const double x = f64(what.c_str());
      if (v) v[k] = x;
    }
  }
}
double ByteReader::f64(const char* what) {
  const std::uint64_t bits = u64(what);
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  if (!std::isfinite(v)) fail(std::string("non-finite value in ") + what);
  return v;
}
bool ByteReader::boolean(const char* what) {
  const std::uint8_t b = u8(what);
  if (b > 1) fail(std::string("invalid flag ") + std::to_string(b) + " in " + what);
  return b == 1;
}
std::string ByteReader::string(const char* what) {
  const std::uint32_t n = u32(what);
  need(n, what);
  std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
  pos_ += n;
  return s;
}
Mat ByteReader::matrix(const std::string& what) {
  const std::uint32_t rows = u32("matrix rows"), cols = u32("matrix columns");
  need_elements(rows, cols, 8, what);
  Mat m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  // Column-major storage in file order (0 x 4e9 costs nothing).
  finite_doubles(m.data(), static_cast<std::size_t>(m.size()), what);
  return m;
}
CMat ByteReader::cmatrix(const std::string& what) {
  const std::uint32_t rows = u32("matrix rows"), cols = u32("matrix columns");
  need_elements(rows, cols, 16, what);
  CMat m(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
  finite_doubles(reinterpret_cast<double*>(m.data()), 2 * static_cast<std::size_t>(m.size()), what);
  return m;
}
ByteReader::Shape ByteReader::skip_cmatrix(const std::string& what) {
  const std::uint32_t rows = u32("matrix rows"), cols = u32("matrix columns");
  need_elements(rows, cols, 16, what);
  finite_doubles(nullptr, 2 * static_cast<std::size_t>(rows) * cols, what);
  return {static_cast<long>(rows), static_cast<long>(cols)};
}
CVec ByteReader::cvector(const std::string& what) {
  const std::uint32_t n = u32("vector length");
  need_elements(n, 1, 16, what);
  CVec v(static_cast<Eigen::Index>(n));
  finite_doubles(reinterpret_cast<double*>(v.data()), 2 * static_cast<std::size_t>(v.size()), what);
  return v;
}
std::vector<double> ByteReader::doubles(const std::string& what) {
  const std::uint32_t n = u32("list length");
  need_elements(n, 1, 8, what);
  std::vector<double> v(n);
  for (double& x : v) x = f64(what.c_str());
  return v;
}
ByteReader::SparseShape ByteReader::sparse_shape(const std::string& what) {
  const std::uint32_t rows = u32("sparse rows"), cols = u32("sparse columns");
  const std::uint64_t nnz = u64("sparse entry count");
  constexpr std::size_t entry_size = 16;  // u32 row, u32 col, f64 value
  if (nnz > static_cast<std::uint64_t>(rows) * cols)
    fail(what + " claims " + std::to_string(nnz) + " entries in a " + dims(rows, cols) + " matrix");
  if (nnz > remaining() / entry_size)
    fail(what + " claims " + std::to_string(nnz) + " entries but only " + std::to_string(remaining()) +
         " bytes remain");
  // Eigen keeps one index per column whatever the entry count, so an empty matrix with a
  // lying column count would still allocate: cap both dimensions.
  if (rows > sparse_dimension_limit || cols > sparse_dimension_limit)
    fail(what + " is " + dims(rows, cols) + ", larger than the limit of " + std::to_string(sparse_dimension_limit));
  return {static_cast<long>(rows), static_cast<long>(cols), nnz};
}

SpMat ByteReader::sparse_entries(const SparseShape& shape, const std::string& what) {
  const std::uint64_t nnz = shape.nnz;
  const std::uint64_t rows = static_cast<std::uint64_t>(shape.rows), cols = static_cast<std::uint64_t>(shape.cols);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(static_cast<std::size_t>(nnz));
  long prev_row = -1, prev_col = -1;
  for (std::uint64_t k = 0; k < nnz; ++k) {
    const std::uint32_t r = u32("sparse row"), c = u32("sparse column");
    const double v = f64(what.c_str());
    if (r >= rows || c >= cols)
      fail(what + " entry (" + std::to_string(r + 1ULL) + ", " + std::to_string(c + 1ULL) + ") lies outside " +
           dims(shape.rows, shape.cols));
    // Strictly increasing (column, row): no duplicates, and one canonical byte form.
    const long lr = static_cast<long>(r), lc = static_cast<long>(c);
    if (lc < prev_col || (lc == prev_col && lr <= prev_row))
      fail(what + " entries are not in column order or repeat an entry");
    prev_row = lr;
    prev_col = lc;
    triplets.emplace_back(static_cast<int>(r), static_cast<int>(c), v);
  }
  SpMat m(shape.rows, shape.cols);
  m.setFromTriplets(triplets.begin(), triplets.end());
  m.makeCompressed();
  return m;
}

}  // namespace dynalist::datafile::detail
