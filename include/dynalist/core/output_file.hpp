// Every output of a run (tapes, listing, JSON, CSV, PDF, PNG) is written through OutputFile, so
// none is lost or overwritten through a planted link:
// - a target that is a regular file or does not exist is written to a temporary created
//   exclusively in the same folder (O_CREAT | O_EXCL | O_NOFOLLOW: a link, FIFO or anything else
//   already at the temporary's name is never followed or opened; another name is taken), then
//   fsynced, renamed over the target and the folder fsynced. Until commit() the previous version
//   of the target is untouched; an OutputFile destroyed without commit() removes its temporary.
//   A name too long to take ".tmp" (but not too long for its folder) gets a short temporary name
//   there instead; a name too long for its folder is refused at once.
// - a target that is a folder, or a link to one, is refused at once ("cannot write: Is a directory").
// - a regular target the process may not write (chmod a-w) is refused at once, not replaced:
//   "cannot write (open <file>): Permission denied".
// - a target that exists and is not a regular file (a terminal, a pipe, /dev/null, a character
//   device) is written to directly and never replaced; a FIFO with no reader is an error, not a hang.
// - a target that is a symbolic link to a regular file, or a dangling one, is not followed: the
//   link itself is replaced by the new file, and the file it named is left as it was.
// - /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N are the process's own descriptor N
//   (a redirect's file with its offset, a pipe, a terminal), written to directly.
// - a run ended by SIGINT, SIGTERM, SIGHUP or SIGPIPE leaves no temporary behind once
//   remove_temporaries_on_signals() is installed (the previous versions stay, as without commit()).
// Every failure throws DataFileError(target, "cannot write (<step> <file>): <strerror>").
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::core {

class OutputFile {
 public:
  // An open descriptor written directly (standard output); `name` is what messages call it.
  struct Descriptor {
    int fd;
    std::string name;
  };

  explicit OutputFile(std::string path);  // creates the temporary (or opens the device); throws
  explicit OutputFile(Descriptor d);      // commit() flushes and closes it
  ~OutputFile();                          // without commit(): the temporary is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t size);  // buffered; throws on a failed write
  void write(std::string_view text) { write(text.data(), text.size()); }
  // Writes what is buffered; a regular target: fsync, rename over the target, fsync the folder.
  // Throws; after a failure the temporary is gone and the previous target is untouched.
  void commit();

  const std::string& path() const { return path_; }
  bool direct() const { return direct_; }  // written straight to a device, pipe or terminal

 private:
  void drain();
  [[noreturn]] void fail(const char* step, std::string file, int err);

  std::string path_;    // as given (messages name it)
  std::string temp_;    // empty when direct
  int slot_ = -1;       // where the signal handler finds temp_ (-1: not kept there)
  int fd_ = -1;
  bool direct_ = false;
  bool committed_ = false;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

// Before any work is done: throws the DataFileError that OutputFile(path) would throw (the
// temporary cannot be created: a missing or read-only folder, a path through a file; a folder in
// the way). Leaves nothing behind. A device, pipe or terminal at path is not opened here (a
// FIFO's reader would take the open and close for the end of the output).
void check_output_path(const std::string& path);

// Before any work, for a folder of outputs that is created when missing (create_directories):
// 0 when the folder can be written or created, else the errno that stops it (ENOTDIR for a
// file in the way, ENOENT for a symbolic link to a missing folder). `exists` says whether the
// folder itself is there; when it is not, the nearest existing path above it is the one checked.
// Creates nothing.
int output_folder_error(const std::string& path, bool& exists);

// Makes the folder `what` ("tapes folder", "study folder") and its parents when missing. Throws
// DataFileError(path, "cannot create the <what>: <reason>"), with the reason "it is a symbolic
// link to a missing folder" for such a link, or DataFileError(path, "<what> is not a folder").
void create_output_folder(const std::string& path, const std::string& what);

// A whole file at once through OutputFile.
void write_output_file(const std::string& path, std::string_view bytes);

// Installs, for SIGINT, SIGTERM, SIGHUP and SIGPIPE, a handler that removes the temporaries of
// the OutputFiles in flight and then ends the process by the same signal (exit status 128 + N
// as the shell reports it). A signal that is ignored when this is called (nohup, a background
// job's SIGINT) stays ignored. For the executable's main(); a library never installs handlers.
void remove_temporaries_on_signals();

// Tests only: `fault(step, file)` is asked before each step ("create", "write", "fsync",
// "close", "rename") and returns an errno to make that step fail (ENOSPC for a full disk), or 0.
// An empty function removes the hook. Not for concurrent use with writes in flight.
using OutputFault = std::function<int(std::string_view step, const std::string& file)>;
void set_output_fault_for_testing(OutputFault fault);

}  // namespace dynalist::core
