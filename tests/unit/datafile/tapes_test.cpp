// Section 2.5 tape logic: INT/NOUTT alternation, TAPE12, the folder lock, failures.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "dynalist/datafile/tapes.hpp"
#include "sample_data.hpp"
#include "temp_folder.hpp"

namespace dynalist::datafile {
namespace {

using testing::TempFolder;
using Bytes = std::vector<unsigned char>;

ComponentDataFile one_component(double name) {
  ComponentDataFile cdf = testing::sample_cdf();
  cdf.components.resize(1);
  cdf.components[0].model.name = name;
  return cdf;
}
double first_name(const ComponentDataFile& cdf) { return cdf.components.at(0).model.name; }

// In-memory files; write_atomic can be told to fail partway, like a full disk would.
class MemoryFileSystem final : public FileSystem {
 public:
  std::map<std::string, Bytes> files;
  bool fail_writes = false;

  bool exists(const std::string& path) override { return files.count(path) != 0; }
  Bytes read(const std::string& path) override {
    auto it = files.find(path);
    if (it == files.end()) throw DataFileError(path, "missing (no such file)");
    return it->second;
  }
  void write_atomic(const std::string& path, const Bytes& bytes) override {
    Bytes& tmp = files[path + ".tmp"];
    tmp.assign(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bytes.size() / 2));
    if (fail_writes) {
      files.erase(path + ".tmp");
      throw DataFileError(path, "cannot write (write " + path + ".tmp): No space left on device");
    }
    files[path] = bytes;
    files.erase(path + ".tmp");
  }
  void create_folder(const std::string&) override {}
};

const Tapes::FolderUse kWrites{.reads_saved = false, .writes = true};
const Tapes::FolderUse kOnlyReads{.reads_saved = true, .writes = false};

TEST(Tapes, StartsWithIntTenAndNouttEleven) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  EXPECT_EQ(tapes.input_tape(), 10);
  EXPECT_EQ(tapes.output_tape(), 11);
  EXPECT_EQ(tapes.path(10), "run/TAPE10");
  EXPECT_EQ(Tapes("run/", fs).path(12), "run/TAPE12");
  EXPECT_EQ(Tapes("", fs).path(11), "TAPE11");
  // An absent tape is an error that names it and the folder, not an empty file.
  try {
    (void)tapes.read_cdf();
    FAIL() << "read a missing TAPE10";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "run/TAPE10");
    EXPECT_EQ(std::string(e.what()), "TAPE10 not found in run: run Segment 1 with NEWTAP=0 first, or place a saved "
                                     "C.D.F. as TAPE10 in the tapes folder");
  }
  try {
    (void)Tapes(".", fs).read_mdf();
    FAIL() << "read a missing TAPE12";
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "./TAPE12");
    EXPECT_EQ(std::string(e.what()).substr(0, 38), "TAPE12 not found in the current folder");
  }
}

TEST(Tapes, AlternatesElevenTenElevenTen) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  const std::vector<int> expected = {11, 10, 11, 10};
  for (int k = 0; k < 4; ++k) {
    const int latest = tapes.write_cdf(one_component(k + 1.0));
    EXPECT_EQ(latest, expected[static_cast<std::size_t>(k)]);
    EXPECT_EQ(tapes.input_tape(), latest);
    EXPECT_EQ(tapes.output_tape(), 21 - latest);
    EXPECT_EQ(first_name(tapes.read_cdf()), k + 1.0);
    // The other tape keeps the version from just before this segment.
    if (k > 0) {
      EXPECT_EQ(first_name(decode_cdf(fs.files.at(tapes.path(21 - latest)), "x")), k + 0.0);
    }
  }
}

TEST(Tapes, FailedWriteLeavesThePreviousTapeAndIntAlone) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  tapes.write_cdf(one_component(1.0));  // now on TAPE11
  tapes.write_cdf(one_component(2.0));  // now on TAPE10, TAPE11 holds 1.00
  const Bytes before11 = fs.files.at("run/TAPE11");
  fs.fail_writes = true;
  try {
    tapes.write_cdf(one_component(3.0));
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "run/TAPE11");
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos);
  }
  EXPECT_EQ(fs.files.at("run/TAPE11"), before11);
  EXPECT_EQ(fs.files.count("run/TAPE11.tmp"), 0U);
  EXPECT_EQ(tapes.input_tape(), 10);
  EXPECT_EQ(first_name(tapes.read_cdf()), 2.0);
}

TEST(Tapes, InvalidDataIsRefusedNamingTheTape) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  ComponentDataFile cdf = one_component(1.0);
  cdf.components[0].model.phi = Mat::Zero(1, 1);
  try {
    tapes.write_cdf(cdf);
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "run/TAPE11");
    EXPECT_EQ(std::string(e.what()), "cannot write: component 1 (1.00): PHI is 1 x 1, expected 2 x 1");
  }
  EXPECT_TRUE(fs.files.empty());
  EXPECT_EQ(tapes.input_tape(), 10);
}

TEST(Tapes, ModalDataFileOnTapeTwelve) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  EXPECT_FALSE(tapes.has_mdf());
  EXPECT_EQ(testing::refusal([&] { (void)tapes.read_mdf(); }),
            "TAPE12 not found in run: run Segment 1 with NFREE > 0 or Segment 3 first, or place a saved M.D.F. as "
            "TAPE12 in the tapes folder");
  const auto written = std::make_shared<const solve::ModalData>(testing::sample_mdf());
  tapes.write_mdf(written);
  EXPECT_TRUE(tapes.has_mdf());
  EXPECT_EQ(fs.files.count("run/TAPE12"), 1U);
  // The run's own write is read back as given, without decoding; once forgotten, from the tape,
  // with the same bits.
  EXPECT_EQ(tapes.read_mdf().get(), written.get());
  tapes.forget_mdf();
  const auto decoded = tapes.read_mdf();
  EXPECT_NE(decoded.get(), written.get());
  testing::expect_bit_equal(*decoded, testing::sample_mdf());
  EXPECT_EQ(tapes.input_tape(), 10);  // TAPE12 does not move INT
  // A write that fails leaves the tape as it was and keeps nothing: the next read decodes the tape.
  tapes.write_mdf(written);
  auto bad = std::make_shared<solve::ModalData>(testing::sample_mdf());
  bad->u_vectors = CMat::Zero(bad->nu + 1, bad->eigenvalues.size());
  EXPECT_THROW(tapes.write_mdf(bad), DataFileError);
  const auto after = tapes.read_mdf();
  EXPECT_NE(after.get(), written.get());
  testing::expect_bit_equal(*after, testing::sample_mdf());
  // A C.D.F. where the M.D.F. belongs is refused by kind, naming the tape.
  fs.files["run/TAPE12"] = encode(one_component(1.0));
  try {
    (void)tapes.read_mdf();
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.formatted(), "run/TAPE12: error: is a C.D.F., expected an M.D.F.");
  }
}

TEST(Tapes, CorruptInputTapeIsRefusedNamingIt) {
  MemoryFileSystem fs;
  Tapes tapes("run", fs);
  Bytes b = encode(one_component(1.0));
  b[40] ^= 0x10;
  fs.files["run/TAPE10"] = b;
  try {
    (void)tapes.read_cdf();
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.formatted(), "run/TAPE10: error: checksum mismatch (file corrupt)");
  }
}

TEST(Tapes, RealFilesAndRestartFromASavedTape) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string folder = dir / "new/tapes";  // created on demand
  {
    Tapes tapes(folder, *fs);
    tapes.lock(kWrites);
    EXPECT_EQ(tapes.write_cdf(testing::sample_cdf()), 11);
    tapes.write_mdf(std::make_shared<const solve::ModalData>(testing::sample_mdf()));
  }
  EXPECT_TRUE(std::filesystem::exists(folder + "/TAPE11"));
  EXPECT_FALSE(std::filesystem::exists(folder + "/TAPE11.tmp"));
  // A later run starts from that C.D.F.: the user copies it to TAPE10 (the manual's rule).
  const std::string restart = dir / "restart";
  std::filesystem::create_directory(restart);
  std::filesystem::copy_file(folder + "/TAPE11", restart + "/TAPE10");
  Tapes again(restart, *fs);
  testing::expect_bit_equal(again.read_cdf(), testing::sample_cdf());
}

TEST(Tapes, LockHeldByAnotherRunIsRefused) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string lock_path = dir / ".dynalist.lock";
  const int other = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0666);
  ASSERT_GE(other, 0);
  ASSERT_EQ(::flock(other, LOCK_EX | LOCK_NB), 0);
  {
    Tapes tapes(dir.str(), *fs);
    try {
      tapes.lock(kWrites);
      FAIL() << "took a lock another run holds";
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.file(), dir.str());
      EXPECT_EQ(std::string(e.what()),
                "tapes folder is in use by another dynalist run (lock held on " + lock_path + ")");
    }
  }
  ::close(other);  // the other run ends
  {
    Tapes first(dir.str(), *fs);
    first.lock(kWrites);
    first.lock(kWrites);  // a second call by the holder is harmless
    Tapes second(dir.str(), *fs);
    EXPECT_THROW(second.lock(kWrites), DataFileError);
  }
  Tapes after(dir.str(), *fs);  // the destructor released it
  EXPECT_NO_THROW(after.lock(kWrites));
}

TEST(Tapes, LockInAnImpossibleFolderFails) {
  auto fs = real_file_system();
  Tapes tapes("/dev/null/tapes", *fs);
  EXPECT_THROW(tapes.lock(kWrites), DataFileError);
}

// Runs that only read share the folder; a writer excludes them and they exclude it.
TEST(Tapes, ReadersShareTheLockAndExcludeAWriter) {
  TempFolder dir;
  auto fs = real_file_system();
  {
    Tapes reader(dir.str(), *fs), other_reader(dir.str(), *fs), writer(dir.str(), *fs);
    reader.lock(kOnlyReads);
    EXPECT_NO_THROW(other_reader.lock(kOnlyReads));
    EXPECT_THROW(writer.lock(kWrites), DataFileError);
  }
  Tapes writer(dir.str(), *fs), reader(dir.str(), *fs);
  writer.lock(kWrites);
  EXPECT_THROW(reader.lock(kOnlyReads), DataFileError);
}

// A run that reads saved tapes needs their folder: a missing one is an error, and is not created;
// a run that only writes creates it.
TEST(Tapes, AMissingFolderIsCreatedOnlyForARunThatWritesFirst) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string folder = dir / "mistyped";
  for (const Tapes::FolderUse use : {kOnlyReads, Tapes::FolderUse{.reads_saved = true, .writes = true}}) {
    Tapes tapes(folder, *fs);
    try {
      tapes.lock(use);
      FAIL() << "locked a missing folder";
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.file(), folder);
      EXPECT_EQ(std::string(e.what()).rfind("tapes folder not found: No such file or directory", 0), 0U) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(folder));
  }
  Tapes nothing(folder, *fs);
  nothing.lock({});  // a run that touches no tape takes nothing
  EXPECT_FALSE(std::filesystem::exists(folder));
  Tapes writer(folder, *fs);
  writer.lock(kWrites);
  EXPECT_TRUE(std::filesystem::is_directory(folder));
}

}  // namespace
}  // namespace dynalist::datafile
