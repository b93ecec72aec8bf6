// The -o listing file. Written through a 256 KiB buffer into the file in place and cut to its
// length when closed, instead of truncating it on open (truncating the last run's listing is slow
// on ext4; docs/performance.md). Pipes and devices (-o /dev/stdout) work as before.
#pragma once
#include <streambuf>
#include <string>
#include <vector>

namespace dynalist::cli {

class ListingFile final : public std::streambuf {
 public:
  // Throws DataFileError(path, "cannot open the listing file for writing").
  explicit ListingFile(const std::string& path);
  ~ListingFile() override;  // closes without reporting; call close() to hear of errors
  ListingFile(const ListingFile&) = delete;
  ListingFile& operator=(const ListingFile&) = delete;

  // Writes what is buffered, cuts a regular file to the length written, closes. Throws
  // DataFileError(path, "cannot write the listing: <reason>") if any write failed.
  void close();

 protected:
  int_type overflow(int_type c) override;
  int sync() override;

 private:
  bool drain();  // the buffer to the file; false (and error_ set) on a failed write
  int finish();  // drain, cut, close once; the errno of the first failure, or 0

  std::string path_;
  int fd_ = -1;
  bool regular_ = false;
  long long written_ = 0;
  int error_ = 0;  // errno of the first failed write
  std::vector<char> buffer_;
};

}  // namespace dynalist::cli
