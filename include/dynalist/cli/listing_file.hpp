// The -o listing file, written through core::OutputFile: the new listing goes to a temporary
// beside the old one and replaces it only when close() succeeds, so a run that cannot write its
// listing (full disk, killed) leaves the previous listing as it was. Devices, pipes and
// terminals (-o /dev/stdout) are written directly.
#pragma once
#include <memory>
#include <streambuf>
#include <string>
#include <vector>

#include "dynalist/core/output_file.hpp"

namespace dynalist::cli {

class ListingFile final : public std::streambuf {
 public:
  // Throws DataFileError(path, "cannot write (create ...): <reason>").
  explicit ListingFile(const std::string& path);
  explicit ListingFile(core::OutputFile::Descriptor d);  // standard output
  ~ListingFile() override;  // without close(): the previous listing stays
  ListingFile(const ListingFile&) = delete;
  ListingFile& operator=(const ListingFile&) = delete;

  // Writes what is buffered and puts the listing in place. Throws the DataFileError of the
  // first failed write (path and reason).
  void close();

 protected:
  int_type overflow(int_type c) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool drain();  // the buffer to the file; false once a write has failed

  core::OutputFile out_;
  std::string error_;  // the first failed write's message
  std::vector<char> buffer_;
};

}  // namespace dynalist::cli
