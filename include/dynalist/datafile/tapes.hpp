// The data files: component data file (C.D.F., TAPE10/TAPE11) and modal data file
// (M.D.F., TAPE12). Binary, little-endian, magic + version + kind + checksum (docs/file-formats.md).
// Writes go to a temporary file that is renamed into place, so a crash never leaves a
// half-written tape.
#pragma once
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

  // The latest C.D.F. (on tape INT); an absent tape reads as an empty file.
  ComponentDataFile read_cdf();
  // Write to NOUTT, then swap INT and NOUTT. Returns the tape now holding the latest version.
  // On failure (DataFileError naming the tape) nothing is swapped and the old tapes survive.
  int write_cdf(const ComponentDataFile& cdf);
  bool has_mdf();
  solve::ModalData read_mdf();
  void write_mdf(const solve::ModalData& mdf);

  // Exclusive lock on the folder for the run (flock on folder/.dynalist.lock, always the real
  // OS, whatever FileSystem is given). Creates the folder if missing; a second call is a no-op;
  // released by the destructor. Throws DataFileError(folder, ...) when another run holds it.
  void lock();

 private:
  std::string folder_;
  FileSystem& fs_;
  int int_ = 10, noutt_ = 11;
  int lock_fd_ = -1;
};

}  // namespace dynalist::datafile
