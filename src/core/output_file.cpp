// POSIX implementation of the safe output writer (include/dynalist/core/output_file.hpp).
#include "dynalist/core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string_view>
#include <utility>

#include "dynalist/core/error.hpp"

namespace dynalist::core {
namespace {

constexpr std::size_t kBufferBytes = 256 * 1024;
constexpr int kTemporaryNameTries = 100;

OutputFault& fault_hook() {
  static OutputFault hook;
  return hook;
}

// The errno a test asked this step to fail with, or 0.
int injected(std::string_view step, const std::string& file) {
  const OutputFault& hook = fault_hook();
  return hook ? hook(step, file) : 0;
}

// The temporaries being written, for the signal handler that removes them: fixed slots and
// lock-free atomics, so that the handler neither allocates nor locks. A slot is free, being
// filled, live (its temporary exists) or taken by the handler (never reused: the run is ending).
enum SlotState : int { kFree, kFilling, kLive, kTaken };
struct TemporarySlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
constexpr int kTemporarySlots = 64;
TemporarySlot temporary_slots[kTemporarySlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// The slot now holding `path`, or -1 when every slot is in use or the path is too long to keep:
// that temporary is then only removed by the ordinary ways (commit, failure, destructor).
int remember_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kTemporarySlots; ++i) {
    int expected = kFree;
    if (!temporary_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(temporary_slots[i].path, path.c_str(), path.size() + 1);
    temporary_slots[i].state.store(kLive);
    return i;
  }
  return -1;
}

// After the temporary was renamed or removed. A slot the handler has taken stays taken.
void forget_temporary(int& slot) {
  if (slot < 0) return;
  int expected = kLive;
  temporary_slots[slot].state.compare_exchange_strong(expected, kFree);
  slot = -1;
}

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

// Removes every live temporary, then dies of the signal as it would have without the handler
// (the shell sees 128 + the signal). Only async-signal-safe calls: unlink, sigaction, raise.
extern "C" void remove_temporaries_and_reraise(int sig) {
  const int saved_errno = errno;
  for (TemporarySlot& slot : temporary_slots) {
    int expected = kLive;
    if (slot.state.compare_exchange_strong(expected, kTaken)) ::unlink(slot.path);
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);  // delivered when the handler returns: the signal is blocked inside it
  errno = saved_errno;
}

std::string parent_folder(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

// The descriptor N a path names when it is one of the process's own streams by name
// (/dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N), else -1. Such a name is the stream the
// run was started with (a redirect's file, with its offset and append mode), not a file to replace.
int own_stream(const std::string& path) {
  if (path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  for (const std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
    if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = path.substr(prefix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(digits);
  }
  return -1;
}

// A symbolic link whose target does not exist.
bool dangling_link(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)) && !std::filesystem::exists(path, ec);
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_.empty()) throw DataFileError(path_, "cannot write: no file named");
  if (const int stream = own_stream(path_); stream >= 0) {
    if (const int err = injected("create", path_)) fail("open", path_, err);
    fd_ = ::fcntl(stream, F_DUPFD_CLOEXEC, 3);
    if (fd_ < 0) fail("open", path_, errno);  // EBADF: the run was started with that stream closed
    direct_ = true;
    buffer_.resize(kBufferBytes);
    return;
  }
  struct stat st {};
  // Follows links: what a write would reach. A path that cannot be looked up is treated as
  // missing; creating its temporary then fails with the reason.
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  // A folder in the way (or a link to one) is refused now, not by the rename after all the work.
  if (exists && S_ISDIR(st.st_mode)) throw DataFileError(path_, std::string("cannot write: ") + std::strerror(EISDIR));
  if (exists && !S_ISREG(st.st_mode)) {
    // A device, pipe, terminal or socket: written to as it is. O_NONBLOCK so that a FIFO nobody
    // reads is an error (ENXIO) instead of a hang; blocking writes afterwards.
    if (const int err = injected("create", path_)) fail("open", path_, err);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) {
      const int err = errno;
      if (err == ENXIO) throw DataFileError(path_, "cannot write: a FIFO with no reader");
      fail("open", path_, err);
    }
    const int flags = ::fcntl(fd_, F_GETFL);
    if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
    direct_ = true;
  } else {
    // A symbolic link is not followed: the rename replaces the link itself, and the file it
    // named (a planted link to someone's file, a saved tape linked in) is left as it was.
    struct stat lst {};
    const bool link = ::lstat(path_.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode);
    // A file its owner made read-only is not replaced behind their back (the rename would be
    // allowed by the folder's permissions alone): refused as a write into it would be.
    if (exists && !link && ::access(path_.c_str(), W_OK) != 0) fail("open", path_, errno);
    // A name the folder cannot hold is refused before anything is written (its temporary's
    // longer name would otherwise be the one reported).
    const std::string folder = parent_folder(path_);
    const std::string base = path_.substr(path_.find_last_of('/') + 1);
    const long name_max = ::pathconf(folder.c_str(), _PC_NAME_MAX);
    if (name_max > 0 && base.size() > static_cast<std::size_t>(name_max)) fail("create", path_, ENAMETOOLONG);
    // Whatever is already at a temporary's name (a crashed run's leftover, a planted link or
    // FIFO) is left alone: the next name is tried. temp_ is set only once the file is ours. A
    // target whose name is too long to take ".tmp" gets a short temporary name in its folder.
    bool short_names = false;
    for (int attempt = 0; attempt < kTemporaryNameTries && fd_ < 0; ++attempt) {
      const std::string unique = "." + std::to_string(::getpid()) + "." + std::to_string(attempt);
      std::string name = short_names ? folder + "/.dynalist" + unique + ".tmp" : path_ + ".tmp";
      if (attempt > 0 && !short_names) name += unique;
      if (const int err = injected("create", name)) fail("create", name, err);
      fd_ = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (fd_ >= 0) {
        temp_ = std::move(name);
        slot_ = remember_temporary(temp_);
      } else if (errno == ENAMETOOLONG && !short_names) {
        short_names = true;
      } else if (errno != EEXIST) {
        fail("create", name, errno);
      }
    }
    if (fd_ < 0) fail("create", path_ + ".tmp", EEXIST);
    if (exists && !link) (void)::fchmod(fd_, st.st_mode & 07777);  // the new version keeps the old one's mode
  }
  buffer_.resize(kBufferBytes);
}

OutputFile::OutputFile(Descriptor d)
    : path_(std::move(d.name)), fd_(d.fd), direct_(true), buffer_(kBufferBytes) {}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
  forget_temporary(slot_);
}

void OutputFile::fail(const char* step, std::string file, int err) {  // by value: it may be temp_
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    temp_.clear();
  }
  forget_temporary(slot_);
  throw DataFileError(path_, std::string("cannot write (") + step + " " + file + "): " + std::strerror(err));
}

void OutputFile::drain() {
  const char* p = buffer_.data();
  std::size_t left = used_;
  used_ = 0;
  const std::string& file = direct_ ? path_ : temp_;
  if (left > 0)
    if (const int err = injected("write", file)) fail("write", file, err);
  while (left > 0) {
    const ssize_t put = ::write(fd_, p, left);
    if (put < 0) {
      if (errno == EINTR) continue;
      fail("write", file, errno);
    }
    p += put;
    left -= static_cast<std::size_t>(put);
  }
}

void OutputFile::write(const void* data, std::size_t size) {
  if (fd_ < 0) throw DataFileError(path_, "cannot write: the file is already closed");
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const std::size_t take = std::min(size, buffer_.size() - used_);
    std::memcpy(buffer_.data() + used_, p, take);
    used_ += take;
    p += take;
    size -= take;
    if (used_ == buffer_.size()) drain();
  }
}

void OutputFile::commit() {
  if (committed_) return;
  if (fd_ < 0) throw DataFileError(path_, "cannot write: the file is already closed");
  drain();
  const std::string file = direct_ ? path_ : temp_;
  if (!direct_) {
    int err = injected("fsync", file);
    if (err == 0 && ::fsync(fd_) != 0) err = errno;
    if (err != 0) fail("fsync", file, err);
  }
  int err = injected("close", file);
  const int rc = ::close(fd_);  // close() reports delayed write errors (NFS, some devices)
  fd_ = -1;
  if (err == 0 && rc != 0) err = errno;
  if (err != 0) fail("close", file, err);
  if (direct_) {
    committed_ = true;
    return;
  }
  err = injected("rename", temp_);
  if (err == 0 && ::rename(temp_.c_str(), path_.c_str()) != 0) err = errno;
  if (err != 0) fail("rename", temp_, err);
  committed_ = true;
  temp_.clear();
  forget_temporary(slot_);
  // Make the rename itself durable. Some file systems cannot fsync a folder; that is not an error.
  const std::string folder = parent_folder(path_);
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    const bool failed = ::fsync(dir) != 0 && errno != EINVAL && errno != ENOTSUP;
    const int fsync_err = errno;
    ::close(dir);
    if (failed)
      throw DataFileError(path_, "written, but cannot fsync the folder " + folder + ": " + std::strerror(fsync_err));
  }
}

int output_folder_error(const std::string& path, bool& exists) {
  namespace fs = std::filesystem;
  fs::path at = path;
  std::error_code ec;
  exists = false;
  // A link to a folder that is not there: create_directories would fail on it (EEXIST) at the end.
  if (dangling_link(at)) return ENOENT;
  while (!fs::exists(at, ec) && at.has_relative_path() && at != at.parent_path()) at = at.parent_path();
  if (at.empty()) at = ".";
  const bool is_folder = fs::is_directory(at, ec);
  exists = is_folder && at == fs::path(path);
  return !is_folder ? ENOTDIR : ::access(at.c_str(), W_OK | X_OK) != 0 ? errno : 0;
}

void check_output_path(const std::string& path) {
  struct stat st {};
  if (!path.empty() && ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode))
    return;  // a device or pipe: written directly when the run opens it
  const OutputFile probe(path);  // a folder is refused; the temporary is removed again without a commit
}

void create_output_folder(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (dangling_link(path))
    throw DataFileError(path, "cannot create the " + what + ": it is a symbolic link to a missing folder");
  fs::create_directories(path, ec);
  if (ec) throw DataFileError(path, "cannot create the " + what + ": " + ec.message());
  if (!fs::is_directory(path, ec)) throw DataFileError(path, what + " is not a folder");
}

void write_output_file(const std::string& path, std::string_view bytes) {
  OutputFile out(path);
  out.write(bytes);
  out.commit();
}

void remove_temporaries_on_signals() {
  for (const int sig : kCleanupSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;  // nohup, a background job
    struct sigaction act {};
    act.sa_handler = remove_temporaries_and_reraise;
    sigemptyset(&act.sa_mask);
    for (const int other : kCleanupSignals) sigaddset(&act.sa_mask, other);  // one handler at a time
    ::sigaction(sig, &act, nullptr);
  }
}

void set_output_fault_for_testing(OutputFault fault) { fault_hook() = std::move(fault); }

}  // namespace dynalist::core
