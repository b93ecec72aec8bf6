// The data files: component data file (C.D.F., TAPE10/TAPE11) and modal data file
// (M.D.F., TAPE12). Binary, little-endian, magic + version + kind + checksum (docs/file-formats.md).
// Writes go to a temporary file that is renamed into place, so a crash never leaves a
// half-written tape.
#pragma once
#include <memory>
#include <string>

#include "dynalist/datafile/file_system.hpp"
#include "dynalist/datafile/format.hpp"

namespace dynalist::datafile {

// TAPE10/TAPE11 alternation of Section 2.5 plus TAPE12, inside one tapes folder.
class Tapes {
 public:
  Tapes(std::string folder, FileSystem& fs);
  ~Tapes();
  Tapes(const Tapes&) = delete;
  Tapes& operator=(const Tapes&) = delete;

  int input_tape() const { return int_; }     // INT: 10 initially
  int output_tape() const { return noutt_; }  // NOUTT: 11 initially
  std::string path(int tape) const;           // folder/TAPE10 ...

  // The latest C.D.F. (on tape INT). An absent tape is DataFileError(tape, "TAPE10 not found in
  // DIR: ...") with what to do.
  ComponentDataFile read_cdf();
  // Write to NOUTT, then swap INT and NOUTT. Returns the tape now holding the latest version.
  // On failure (DataFileError naming the tape) nothing is swapped and the old tapes survive.
  int write_cdf(const ComponentDataFile& cdf);
  bool has_mdf();
  // The M.D.F. on TAPE12; an absent tape is DataFileError(tape, "TAPE12 not found in DIR: ...").
  // The content this run wrote last, unless forgotten, is returned as it was given to write_mdf:
  // a Segment 4 after the Segment 1 or 3 that wrote it does not decode the tape again (the same
  // values: the file holds every double bit for bit, and a held write failure is still thrown).
  std::shared_ptr<const solve::ModalData> read_mdf();
  // Writes TAPE12 and keeps `mdf` for read_mdf until the next write or forget_mdf.
  void write_mdf(std::shared_ptr<const solve::ModalData> mdf);
  // Releases the content kept by write_mdf (a case that does not read TAPE12 needs its memory).
  void forget_mdf() { written_mdf_.reset(); }

  // Takes the tapes folder for the run, as `use` says (flock on folder/.dynalist.lock, always the
  // real OS, whatever FileSystem is given); a second call is a no-op; released by the destructor.
  // - A run that reads a tape it has not written (reads_saved) needs the folder: a missing one is
  //   DataFileError(folder, "tapes folder not found: ...") and is not created.
  // - A run that writes tapes: the folder is created if missing (with its parents), and the lock
  //   is exclusive (the lock file is created).
  // - A run that only reads: a shared lock, so that readers run side by side and never while a
  //   writer runs; no lock at all when the lock file is missing and cannot be created (a read-only
  //   folder or file system) or the file system takes no locks. Tapes are replaced by rename, so
  //   such a reader still sees each tape whole.
  // Throws DataFileError(folder, ...) when another run holds the lock (exclusive against shared).
  struct FolderUse {
    bool reads_saved = false;  // reads a tape this run has not written first
    bool writes = false;       // writes a tape
  };
  void lock(FolderUse use);

 private:
  std::string folder_;
  FileSystem& fs_;
  int int_ = 10, noutt_ = 11;
  int lock_fd_ = -1;
  std::shared_ptr<const solve::ModalData> written_mdf_;
};

}  // namespace dynalist::datafile
