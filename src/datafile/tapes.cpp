// Section 2.5: TAPE INT holds the latest C.D.F., NOUTT receives the next one, then they swap.
#include "dynalist/datafile/tapes.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "dynalist/core/error.hpp"

namespace dynalist::datafile {

namespace {
std::string join(const std::string& folder, const std::string& name) {
  if (folder.empty()) return name;
  return folder.back() == '/' ? folder + name : folder + "/" + name;
}

std::string shown_folder(const std::string& folder) {
  return folder.empty() || folder == "." ? std::string("the current folder") : folder;
}

// flock, retried when a signal interrupts it: 0 or the errno.
int flock_errno(int fd, int operation) {
  int rc = 0;
  do {
    rc = ::flock(fd, operation | LOCK_NB);
  } while (rc != 0 && errno == EINTR);
  return rc == 0 ? 0 : errno;
}

// The file system has no locks for this file (some network file systems).
bool no_locks_here(int err) { return err == ENOLCK || err == EOPNOTSUPP || err == ENOTSUP || err == EINVAL; }

// The lock file cannot be created because the folder may not be written (for this user, or at all).
bool read_only_folder(int err) { return err == EACCES || err == EROFS || err == EPERM; }
}  // namespace

Tapes::Tapes(std::string folder, FileSystem& fs) : folder_(std::move(folder)), fs_(fs) {}

Tapes::~Tapes() {
  // Writes still in flight (write_behind) land before the folder is unlocked. A failure stays
  // with the file system, whose owner reports it.
  try {
    fs_.flush();
  } catch (...) {
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);  // closing releases the flock
}

std::string Tapes::path(int tape) const { return join(folder_, "TAPE" + std::to_string(tape)); }

ComponentDataFile Tapes::read_cdf() {
  const std::string p = path(int_);
  if (!fs_.exists(p))
    throw DataFileError(p, "TAPE" + std::to_string(int_) + " not found in " + shown_folder(folder_) +
                               ": run Segment 1 with NEWTAP=0 first, or place a saved C.D.F. as TAPE10 in the tapes folder");
  return decode_cdf(fs_.read(p), p);
}

int Tapes::write_cdf(const ComponentDataFile& cdf) {
  const std::string p = path(noutt_);
  std::vector<unsigned char> bytes;
  try {
    bytes = encode(cdf);
  } catch (const DataFileError& e) {
    throw DataFileError(p, e.what());
  }
  if (!folder_.empty()) fs_.create_folder(folder_);
  fs_.write_atomic_owned(p, std::move(bytes));
  std::swap(int_, noutt_);  // only after a successful write: a failed one leaves INT on the old tape
  return int_;
}

bool Tapes::has_mdf() { return fs_.exists(path(12)); }

std::shared_ptr<const solve::ModalData> Tapes::read_mdf() {
  const std::string p = path(12);
  if (!fs_.exists(p))
    throw DataFileError(p, "TAPE12 not found in " + shown_folder(folder_) +
                               ": run Segment 1 with NFREE > 0 or Segment 3 first, or place a saved M.D.F. as TAPE12 "
                               "in the tapes folder");
  if (written_mdf_) return written_mdf_;
  return std::make_shared<const solve::ModalData>(decode_mdf(fs_.read(p), p));
}

void Tapes::write_mdf(std::shared_ptr<const solve::ModalData> mdf) {
  written_mdf_.reset();  // the tape is about to change: a failed write must not leave the old content
  const std::string p = path(12);
  std::vector<unsigned char> bytes;
  try {
    bytes = encode(*mdf);
  } catch (const DataFileError& e) {
    throw DataFileError(p, e.what());
  }
  if (!folder_.empty()) fs_.create_folder(folder_);
  fs_.write_atomic_owned(p, std::move(bytes));
  written_mdf_ = std::move(mdf);
}

void Tapes::lock(FolderUse use) {
  if (lock_fd_ >= 0 || (!use.reads_saved && !use.writes)) return;  // already ours, or no tape is touched
  const std::string folder = folder_.empty() ? std::string(".") : folder_;
  struct stat st {};
  const bool exists = ::stat(folder.c_str(), &st) == 0;
  if (!exists && use.reads_saved)
    throw DataFileError(folder, std::string("tapes folder not found: ") + std::strerror(errno) +
                                    " (the run reads a tape from it; only a run that writes tapes before reading "
                                    "any creates the folder)");
  if (use.writes) fs_.create_folder(folder);
  else if (!S_ISDIR(st.st_mode)) throw DataFileError(folder, "tapes folder is not a folder");
  const std::string lock_path = join(folder_, ".dynalist.lock");
  int fd = ::open(lock_path.c_str(), (use.writes ? O_RDWR | O_CREAT : O_RDONLY) | O_CLOEXEC, 0666);
  if (fd < 0 && !use.writes && errno == ENOENT) {
    fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0 && read_only_folder(errno)) return;  // nobody can lock this folder: read without a lock
  }
  if (fd < 0) throw DataFileError(folder, "cannot open the lock file " + lock_path + ": " + std::strerror(errno));
  const int err = flock_errno(fd, use.writes ? LOCK_EX : LOCK_SH);
  if (err != 0) {
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw DataFileError(folder, "tapes folder is in use by another dynalist run (lock held on " + lock_path + ")");
    if (!use.writes && no_locks_here(err)) return;
    throw DataFileError(folder, "cannot lock " + lock_path + ": " + std::strerror(err));
  }
  lock_fd_ = fd;
}

}  // namespace dynalist::datafile
