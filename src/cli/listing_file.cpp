#include "dynalist/cli/listing_file.hpp"

#include "dynalist/core/error.hpp"

namespace dynalist::cli {

ListingFile::ListingFile(const std::string& path) : out_(path), buffer_(64 * 1024) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

ListingFile::ListingFile(core::OutputFile::Descriptor d) : out_(std::move(d)), buffer_(64 * 1024) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

ListingFile::~ListingFile() = default;

bool ListingFile::drain() {
  const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  if (!error_.empty()) return false;
  try {
    out_.write(buffer_.data(), n);
  } catch (const DataFileError& e) {
    error_ = e.what();
  }
  return error_.empty();
}

ListingFile::int_type ListingFile::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

std::streamsize ListingFile::xsputn(const char* s, std::streamsize n) {
  if (n > epptr() - pptr()) {  // a long piece goes straight to the file's own buffer
    if (!drain()) return 0;
    try {
      out_.write(s, static_cast<std::size_t>(n));
    } catch (const DataFileError& e) {
      error_ = e.what();
      return 0;
    }
    return n;
  }
  traits_type::copy(pptr(), s, static_cast<std::size_t>(n));
  pbump(static_cast<int>(n));
  return n;
}

int ListingFile::sync() { return drain() ? 0 : -1; }

void ListingFile::close() {
  drain();
  if (error_.empty()) {
    try {
      out_.commit();
    } catch (const DataFileError& e) {
      error_ = e.what();
    }
  }
  if (!error_.empty()) throw DataFileError(out_.path(), error_);
}

}  // namespace dynalist::cli
