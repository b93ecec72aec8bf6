// Where tape bytes go: the real file system, or a test double that fails on demand.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace dynalist::datafile {

class FileSystem {
 public:
  virtual ~FileSystem() = default;
  virtual bool exists(const std::string& path) = 0;
  virtual std::vector<unsigned char> read(const std::string& path) = 0;  // throws DataFileError
  // Atomic replace: a temporary beside path, flushed, renamed. Throws DataFileError; the old file survives.
  virtual void write_atomic(const std::string& path, const std::vector<unsigned char>& bytes) = 0;
  // The same with the bytes handed over, for a writer that keeps them (an M.D.F. of a long train
  // is tens of megabytes); the default writes them as write_atomic does.
  virtual void write_atomic_owned(const std::string& path, std::vector<unsigned char>&& bytes) {
    write_atomic(path, bytes);
  }
  // Make a folder (and its parents) if missing. Throws DataFileError(path, reason).
  // Not pure so existing test doubles keep compiling; the default uses the real file system.
  virtual void create_folder(const std::string& path);
  // Returns once every write_atomic so far is durable. Throws the DataFileError of a write that
  // failed (every later call throws it again). The default is for writers that finish before
  // write_atomic returns.
  virtual void flush() {}
};

// The operating system's files. write_atomic is core::write_output_file (a temporary created
// exclusively beside the tape, fsynced, renamed over it, the folder fsynced); on failure the
// temporary is removed and the previous file is untouched. read() opens with O_NONBLOCK and
// refuses anything but a regular file.
std::unique_ptr<FileSystem> real_file_system();

// `inner` with its write_atomic done by one background thread, in call order, so the run computes
// while the fsyncs wait (write_behind.cpp). A path with a write still queued reads its new bytes
// from memory. After a failed write the rest of the queue is dropped (the files on disk are what
// the synchronous run would have left when it stopped there), and every later call throws that
// failure. The destructor finishes the queue.
std::unique_ptr<FileSystem> write_behind(std::unique_ptr<FileSystem> inner);

}  // namespace dynalist::datafile
