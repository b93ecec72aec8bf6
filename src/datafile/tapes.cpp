// Section 2.5: TAPE INT holds the latest C.D.F., NOUTT receives the next one, then they swap.
#include "dynalist/datafile/tapes.hpp"

#include <fcntl.h>
#include <sys/file.h>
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
  if (!fs_.exists(p)) return {};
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
  fs_.write_atomic(p, bytes);
  std::swap(int_, noutt_);  // only after a successful write: a failed one leaves INT on the old tape
  return int_;
}

bool Tapes::has_mdf() { return fs_.exists(path(12)); }

solve::ModalData Tapes::read_mdf() {
  const std::string p = path(12);
  if (!fs_.exists(p)) throw DataFileError(p, "no modal data file (M.D.F.): run Segment 1 or 3 first");
  return decode_mdf(fs_.read(p), p);
}

void Tapes::write_mdf(const solve::ModalData& mdf) {
  const std::string p = path(12);
  std::vector<unsigned char> bytes;
  try {
    bytes = encode(mdf);
  } catch (const DataFileError& e) {
    throw DataFileError(p, e.what());
  }
  if (!folder_.empty()) fs_.create_folder(folder_);
  fs_.write_atomic(p, bytes);
}

void Tapes::lock() {
  if (lock_fd_ >= 0) return;  // already ours
  const std::string folder = folder_.empty() ? std::string(".") : folder_;
  fs_.create_folder(folder);
  const std::string lock_path = join(folder_, ".dynalist.lock");
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd < 0) throw DataFileError(folder, "cannot open the lock file " + lock_path + ": " + std::strerror(errno));
  int rc = 0;
  do {
    rc = ::flock(fd, LOCK_EX | LOCK_NB);
  } while (rc != 0 && errno == EINTR);
  if (rc != 0) {
    const int err = errno;
    ::close(fd);
    if (err == EWOULDBLOCK)
      throw DataFileError(folder, "tapes folder is in use by another dynalist run (lock held on " + lock_path + ")");
    throw DataFileError(folder, "cannot lock " + lock_path + ": " + std::strerror(err));
  }
  lock_fd_ = fd;
}

}  // namespace dynalist::datafile
