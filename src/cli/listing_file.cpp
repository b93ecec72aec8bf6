#include "dynalist/cli/listing_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "dynalist/core/error.hpp"

namespace dynalist::cli {

ListingFile::ListingFile(const std::string& path) : path_(path), buffer_(256 * 1024) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw DataFileError(path, "cannot open the listing file for writing");
  struct stat st {};
  regular_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

ListingFile::~ListingFile() { finish(); }

bool ListingFile::drain() {
  const char* p = pbase();
  std::size_t left = static_cast<std::size_t>(pptr() - pbase());
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  while (left > 0 && error_ == 0) {
    const ssize_t put = ::write(fd_, p, left);
    if (put < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
      break;
    }
    p += put;
    left -= static_cast<std::size_t>(put);
    written_ += put;
  }
  return error_ == 0;
}

ListingFile::int_type ListingFile::overflow(int_type c) {
  if (!drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int ListingFile::sync() { return drain() ? 0 : -1; }

int ListingFile::finish() {
  if (fd_ < 0) return error_;
  drain();
  // The old listing's tail, past what this run wrote, goes (a pipe or device has none).
  if (error_ == 0 && regular_ && ::ftruncate(fd_, written_) != 0) error_ = errno;
  if (::close(fd_) != 0 && error_ == 0) error_ = errno;
  fd_ = -1;
  return error_;
}

void ListingFile::close() {
  if (finish() != 0) throw DataFileError(path_, std::string("cannot write the listing: ") + std::strerror(error_));
}

}  // namespace dynalist::cli
