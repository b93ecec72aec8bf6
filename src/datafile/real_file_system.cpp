// POSIX files: tapes are read only from regular files and written through core::OutputFile.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dynalist/core/error.hpp"
#include "dynalist/core/output_file.hpp"
#include "dynalist/datafile/file_system.hpp"

namespace dynalist::datafile {

namespace {

std::string errno_text(int err) { return std::strerror(err); }

// Closes the descriptor on every path out of a function.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

class RealFileSystem final : public FileSystem {
 public:
  bool exists(const std::string& path) override {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0;
  }

  std::vector<unsigned char> read(const std::string& path) override {
    // O_NONBLOCK: a FIFO planted as a tape opens at once (and is refused below) instead of
    // waiting for a writer.
    Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (fd.get() < 0) {
      const int err = errno;
      throw DataFileError(path, err == ENOENT ? "missing (no such file)" : "cannot open: " + errno_text(err));
    }
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) throw DataFileError(path, "cannot read: " + errno_text(errno));
    if (!S_ISREG(st.st_mode)) throw DataFileError(path, "cannot read: not a regular file");
    std::vector<unsigned char> bytes;
    bytes.reserve(static_cast<std::size_t>(st.st_size));  // the file's real size, not a claimed one
    unsigned char buf[65536];
    for (;;) {
      const ssize_t got = ::read(fd.get(), buf, sizeof buf);
      if (got < 0) {
        if (errno == EINTR) continue;
        throw DataFileError(path, "cannot read: " + errno_text(errno));
      }
      if (got == 0) break;
      bytes.insert(bytes.end(), buf, buf + got);
    }
    return bytes;
  }

  void write_atomic(const std::string& path, const std::vector<unsigned char>& bytes) override {
    core::write_output_file(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }
};

}  // namespace

void FileSystem::create_folder(const std::string& path) { core::create_output_folder(path, "tapes folder"); }

std::unique_ptr<FileSystem> real_file_system() { return std::make_unique<RealFileSystem>(); }

}  // namespace dynalist::datafile
