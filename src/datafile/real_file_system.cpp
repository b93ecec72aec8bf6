// POSIX files: atomic replace by temp file + fsync + rename + folder fsync.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/file_system.hpp"

namespace dynalist::datafile {

namespace {

std::string errno_text(int err) { return std::strerror(err); }

std::string parent_folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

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
  int release_and_close() {  // returns close()'s result, which reports delayed write errors
    const int fd = fd_;
    fd_ = -1;
    return ::close(fd);
  }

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
    Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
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
    const std::string tmp = path + ".tmp";
    auto fail = [&](const std::string& step, int err) {
      ::unlink(tmp.c_str());
      throw DataFileError(path, "cannot write (" + step + " " + tmp + "): " + errno_text(err));
    };
    {
      Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666));
      if (fd.get() < 0) {
        const int err = errno;
        // Nothing was created, so there is nothing to remove (a stale .tmp of a crash may remain).
        throw DataFileError(path, "cannot write (create " + tmp + "): " + errno_text(err));
      }
      std::size_t done = 0;
      while (done < bytes.size()) {
        const ssize_t put = ::write(fd.get(), bytes.data() + done, bytes.size() - done);
        if (put < 0) {
          if (errno == EINTR) continue;
          fail("write", errno);
        }
        done += static_cast<std::size_t>(put);
      }
      if (::fsync(fd.get()) != 0) fail("fsync", errno);
      if (fd.release_and_close() != 0) fail("close", errno);
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename", errno);
    // Make the rename itself durable. Some file systems cannot fsync a folder; that is not an error.
    const std::string folder = parent_folder(path);
    Fd dir(::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir.get() >= 0 && ::fsync(dir.get()) != 0 && errno != EINVAL && errno != ENOTSUP)
      throw DataFileError(path, "written, but cannot fsync the folder " + folder + ": " + errno_text(errno));
  }
};

}  // namespace

void FileSystem::create_folder(const std::string& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw DataFileError(path, "cannot create the tapes folder: " + ec.message());
  if (!std::filesystem::is_directory(path, ec)) throw DataFileError(path, "tapes folder is not a folder");
}

std::unique_ptr<FileSystem> real_file_system() { return std::make_unique<RealFileSystem>(); }

}  // namespace dynalist::datafile
