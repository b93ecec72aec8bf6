// The real writer: atomic replace, and on failure the previous file is untouched.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/file_system.hpp"
#include "temp_folder.hpp"

namespace dynalist::datafile {
namespace {

using testing::slurp;
using testing::spit;
using testing::TempFolder;
using Bytes = std::vector<unsigned char>;

TEST(RealFileSystem, WritesReplacesAndLeavesNoTemporary) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string p = dir / "TAPE11";
  EXPECT_FALSE(fs->exists(p));
  fs->write_atomic(p, Bytes{1, 2, 3});
  EXPECT_TRUE(fs->exists(p));
  EXPECT_EQ(fs->read(p), (Bytes{1, 2, 3}));
  fs->write_atomic(p, Bytes{9});
  EXPECT_EQ(slurp(p), Bytes{9});
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  fs->write_atomic(p, Bytes{});
  EXPECT_TRUE(fs->read(p).empty());
}

TEST(RealFileSystem, ReadOfMissingFileNamesIt) {
  TempFolder dir;
  auto fs = real_file_system();
  try {
    (void)fs->read(dir / "TAPE12");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), dir / "TAPE12");
    EXPECT_STREQ(e.what(), "missing (no such file)");
  }
  EXPECT_THROW((void)fs->read(dir.str()), DataFileError);  // a folder is not a tape
}

// Tests run as root, where permission bits do not stop a write, so use paths that no one can create.
TEST(RealFileSystem, UnwritablePlacesThrowAndNameTheFile) {
  TempFolder dir;
  auto fs = real_file_system();
  for (const std::string& p : {std::string("/dev/null/TAPE11"), (dir / "no-such-folder/TAPE11").string()}) {
    try {
      fs->write_atomic(p, Bytes{1});
      FAIL() << p;
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.file(), p);
      EXPECT_NE(std::string(e.what()).find("cannot write (create " + p + ".tmp): "), std::string::npos) << e.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "no-such-folder"));
}

TEST(RealFileSystem, SomethingAtTheTemporarysNameIsLeftAlone) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string p = dir / "TAPE10";
  spit(p, Bytes{7, 7, 7});
  std::filesystem::create_directory(p + ".tmp");  // not ours: another temporary name is taken
  fs->write_atomic(p, Bytes{1});
  EXPECT_EQ(slurp(p), (Bytes{1}));
  EXPECT_TRUE(std::filesystem::is_directory(p + ".tmp"));
}

TEST(RealFileSystem, AFifoAsATapeIsRefusedAtOnce) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string p = dir / "TAPE10";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  try {
    (void)fs->read(p);  // would wait for a writer without O_NONBLOCK
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_STREQ(e.what(), "cannot read: not a regular file");
  }
}

TEST(RealFileSystem, AFolderInTheWayIsRefusedAndLeavesNoTemporary) {
  TempFolder dir;
  auto fs = real_file_system();
  const std::string p = dir / "TAPE10";
  std::filesystem::create_directories(p + "/occupied");  // a folder is never replaced by a file
  try {
    fs->write_atomic(p, Bytes{1, 2});
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(std::string(e.what()), "cannot write: Is a directory");
  }
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  EXPECT_TRUE(std::filesystem::is_directory(p + "/occupied"));
}

TEST(RealFileSystem, CreateFolderMakesParentsAndRefusesAFile) {
  TempFolder dir;
  auto fs = real_file_system();
  fs->create_folder(dir / "a/b/tapes");
  EXPECT_TRUE(std::filesystem::is_directory(dir / "a/b/tapes"));
  fs->create_folder(dir / "a/b/tapes");  // already there: fine
  spit(dir / "plain", Bytes{1});
  EXPECT_THROW(fs->create_folder(dir / "plain"), DataFileError);
  EXPECT_THROW(fs->create_folder("/dev/null/tapes"), DataFileError);
  // A link to a folder that is not there is named as such (create_directories says "File exists").
  std::filesystem::create_symlink("missing", dir / "link");
  try {
    fs->create_folder(dir / "link");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot create the tapes folder: it is a symbolic link to a missing folder");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}

}  // namespace
}  // namespace dynalist::datafile
