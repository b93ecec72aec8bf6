// Little-endian byte writer and a bounds-checked reader for the data file payloads.
// Internal to the datafile stage.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dynalist/core/linalg.hpp"

namespace dynalist::datafile::detail {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void i32(int v) { u32(static_cast<std::uint32_t>(v)); }
  void f64(double v);
  void boolean(bool v) { u8(v ? 1 : 0); }
  void raw(const void* data, std::size_t size);
  void string(const std::string& s);
  void size(std::size_t n);  // a count as u32; throws DataFileError when it does not fit
  void matrix(const Mat& m);
  void cmatrix(const CMat& m);
  void cvector(const CVec& v);
  void doubles(const std::vector<double>& v);
  void sparse(const SpMat& m);

  void reserve(std::size_t n) { out_.reserve(n); }
  std::vector<unsigned char>& bytes() { return out_; }

 private:
  void doubles_of(const double* v, std::size_t count);

  std::vector<unsigned char> out_;
};

// Every read checks the remaining bytes first, and every count is checked against what
// is left BEFORE anything is allocated. Failures throw DataFileError(label, reason).
class ByteReader {
 public:
  ByteReader(const unsigned char* data, std::size_t size, std::string label)
      : data_(data), size_(size), label_(std::move(label)) {}

  std::uint8_t u8(const char* what);
  std::uint32_t u32(const char* what);
  std::uint64_t u64(const char* what);
  int i32(const char* what);           // any signed value
  int count(const char* what);         // non-negative i32
  double f64(const char* what);        // finite only
  bool boolean(const char* what);      // 0 or 1 only
  std::string string(const char* what);
  Mat matrix(const std::string& what);
  CMat cmatrix(const std::string& what);
  // A complex matrix checked as cmatrix checks it, where it lies, and passed over: its shape
  // alone (encode's read-back keeps nothing, and need not copy tens of megabytes to do so).
  struct Shape {
    long rows = 0, cols = 0;
  };
  Shape skip_cmatrix(const std::string& what);
  CVec cvector(const std::string& what);
  std::vector<double> doubles(const std::string& what);
  // A sparse matrix in two steps, so its dimensions can be checked before any allocation.
  struct SparseShape {
    long rows = 0, cols = 0;
    std::uint64_t nnz = 0;
  };
  SparseShape sparse_shape(const std::string& what);
  SpMat sparse_entries(const SparseShape& shape, const std::string& what);

  std::size_t remaining() const { return size_ - pos_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& reason) const;

 private:
  void need(std::size_t n, const char* what);
  // count doubles into v, each finite; v = nullptr: checked where they lie, nothing copied.
  void finite_doubles(double* v, std::size_t count, const std::string& what);
  // rows x cols elements of elem_size bytes must fit in what is left.
  void need_elements(std::uint64_t rows, std::uint64_t cols, std::size_t elem_size, const std::string& what);

  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::string label_;
};

// "2 x 3"
std::string dims(long rows, long cols);

}  // namespace dynalist::datafile::detail
