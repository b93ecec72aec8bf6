// The data files: component data file (C.D.F., TAPE10/TAPE11) and modal data file
// (M.D.F., TAPE12). Binary, little-endian, magic + version + kind + checksum (docs/file-formats.md).
// Writes go to a temporary file that is renamed into place, so a crash never leaves a
// half-written tape.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "dynalist/solve/component_modes.hpp"
#include "dynalist/solve/modal_data.hpp"

namespace dynalist::datafile {

struct ComponentDataFile {
  std::vector<solve::ComponentData> components;  // C.D.F. order
};

// Serialisation to/from bytes; decode throws DataFileError(file_label, reason).
std::vector<unsigned char> encode(const ComponentDataFile& cdf);
std::vector<unsigned char> encode(const solve::ModalData& mdf);
ComponentDataFile decode_cdf(const std::vector<unsigned char>& bytes, const std::string& file_label);
solve::ModalData decode_mdf(const std::vector<unsigned char>& bytes, const std::string& file_label);

// Where bytes go: the real file system, or a test double that fails on demand.
class FileSystem {
 public:
  virtual ~FileSystem() = default;
  virtual bool exists(const std::string& path) = 0;
  virtual std::vector<unsigned char> read(const std::string& path) = 0;  // throws DataFileError
  // Atomic replace: write path + ".tmp", flush, rename. Throws DataFileError; the old file survives.
  virtual void write_atomic(const std::string& path, const std::vector<unsigned char>& bytes) = 0;
};
std::unique_ptr<FileSystem> real_file_system();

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
  int write_cdf(const ComponentDataFile& cdf);
  bool has_mdf();
  solve::ModalData read_mdf();
  void write_mdf(const solve::ModalData& mdf);

  // Exclusive lock on the folder for the run (flock on folder/.dynalist.lock).
  // Throws DataFileError when another run holds it.
  void lock();

 private:
  std::string folder_;
  FileSystem& fs_;
  int int_ = 10, noutt_ = 11;
  int lock_fd_ = -1;
};

}  // namespace dynalist::datafile
