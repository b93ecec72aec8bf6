// The safe output writer: a regular or missing target is replaced through an exclusive temporary;
// links and FIFOs planted at the temporary's name are never followed or opened; devices and pipes
// are written directly and never replaced; a failed write leaves the previous version; a folder is
// refused at once; a signal that ends the process removes the temporaries in flight.
#include "dynalist/core/output_file.hpp"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dynalist/core/error.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::core {
namespace {

namespace fs = std::filesystem;
using testing::TempFolder;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Only the temporaries a test planted remain beside `target`.
int count_entries(const fs::path& folder) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
  return n;
}

// Removes the fault hook when a test ends, however it ends.
struct FaultGuard {
  explicit FaultGuard(OutputFault f) { set_output_fault_for_testing(std::move(f)); }
  ~FaultGuard() { set_output_fault_for_testing({}); }
};

TEST(OutputFile, WritesReplacesKeepsTheModeAndLeavesNoTemporary) {
  TempFolder dir;
  const fs::path p = dir / "out.json";
  write_output_file(p, "first\n");
  ASSERT_EQ(::chmod(p.c_str(), 0640), 0);
  write_output_file(p, "second\n");
  EXPECT_EQ(slurp(p), "second\n");
  EXPECT_EQ(fs::status(p).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(count_entries(dir.path()), 1);
}

TEST(OutputFile, WithoutCommitThePreviousVersionStays) {
  TempFolder dir;
  const fs::path p = dir / "sp1.lst";
  spit(p, "GOOD LISTING\n");
  {
    OutputFile out(p);
    out.write(std::string(600000, 'x'));  // past the buffer: bytes reached the temporary
  }
  EXPECT_EQ(slurp(p), "GOOD LISTING\n");
  EXPECT_EQ(count_entries(dir.path()), 1);
}

TEST(OutputFile, ASymlinkPlantedAtTheTemporaryIsNotFollowed) {
  TempFolder dir;
  const fs::path victim = dir / "victim";
  spit(victim, "PRECIOUS\n");
  const fs::path p = dir / "TAPE12";
  fs::create_symlink(victim, p.string() + ".tmp");
  write_output_file(p, "M.D.F.");
  EXPECT_EQ(slurp(victim), "PRECIOUS\n");
  EXPECT_TRUE(fs::is_symlink(p.string() + ".tmp"));
  EXPECT_FALSE(fs::is_symlink(p));
  EXPECT_EQ(slurp(p), "M.D.F.");
  EXPECT_EQ(count_entries(dir.path()), 3);  // victim, the planted link, TAPE12
}

TEST(OutputFile, AFifoPlantedAtTheTemporaryIsNotOpened) {
  TempFolder dir;
  const fs::path p = dir / "out.json";
  ASSERT_EQ(::mkfifo((p.string() + ".tmp").c_str(), 0600), 0);
  write_output_file(p, "{}\n");  // would block forever if the FIFO were opened
  EXPECT_EQ(slurp(p), "{}\n");
  EXPECT_TRUE(fs::is_fifo(p.string() + ".tmp"));
}

// A link at the output is not followed: the link is replaced by the new file, and the file it
// named (someone else's, read-only or not, or a saved tape linked in) is left as it was; a
// dangling link likewise.
TEST(OutputFile, ALinkAtTheTargetIsReplacedAndItsFileLeftAlone) {
  TempFolder dir;
  fs::create_directory(dir / "real");
  spit(dir / "real/sp1.lst", "OLD\n");
  spit(dir / "real/locked", "KEEP\n");
  fs::permissions(dir / "real/locked", fs::perms::owner_read);
  fs::create_symlink(dir / "real/sp1.lst", dir / "sp1.lst");
  fs::create_symlink("real/locked", dir / "locked.lst");
  fs::create_symlink("real/missing", dir / "dangling.lst");
  for (const char* name : {"sp1.lst", "locked.lst", "dangling.lst"}) {
    write_output_file(dir / name, "NEW\n");
    EXPECT_FALSE(fs::is_symlink(dir / name)) << name;
    EXPECT_EQ(slurp(dir / name), "NEW\n") << name;
  }
  EXPECT_EQ(slurp(dir / "real/sp1.lst"), "OLD\n");
  EXPECT_EQ(slurp(dir / "real/locked"), "KEEP\n");
  EXPECT_FALSE(fs::exists(dir / "real/missing"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "real"), fs::directory_iterator()), 2);  // no temporary
}

// /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N are the process's descriptor N as it
// is: a file it was redirected to is written at the descriptor's offset (after what is already
// there), neither replaced nor truncated; a closed descriptor is an error.
TEST(OutputFile, TheProcessOwnStreamsAreWrittenWhereTheyPoint) {
  TempFolder dir;
  const fs::path file = dir / "redirect.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "before\n", 7), 7);
  struct stat before {};
  ASSERT_EQ(::stat(file.c_str(), &before), 0);
  for (const std::string& name : {"/dev/fd/" + std::to_string(fd), "/proc/self/fd/" + std::to_string(fd)})
    write_output_file(name, name + "\n");
  struct stat st {};
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_ino, before.st_ino);  // the same file, not a new one renamed over it
  EXPECT_EQ(slurp(file), "before\n/dev/fd/" + std::to_string(fd) + "\n/proc/self/fd/" + std::to_string(fd) + "\n");
  ::close(fd);
  try {
    write_output_file("/dev/fd/" + std::to_string(fd), "x");
    ADD_FAILURE() << "a closed descriptor was written";
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find("Bad file descriptor"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(OutputFile, ADeviceIsWrittenToAndNeverReplaced) {
  TempFolder dir;
  const fs::path null_copy = dir / "null";
  const fs::path full_copy = dir / "full";
  if (::mknod(null_copy.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      ::mknod(full_copy.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod needs root: " << std::strerror(errno);
  write_output_file(null_copy, "discarded\n");
  EXPECT_TRUE(fs::is_character_file(null_copy));
  try {
    write_output_file(full_copy, "no room\n");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), full_copy.string());
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_character_file(full_copy));
  EXPECT_EQ(count_entries(dir.path()), 2);
}

TEST(OutputFile, AFifoWithNoReaderIsAnErrorNotAHang) {
  TempFolder dir;
  const fs::path p = dir / "pipe";
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  try {
    write_output_file(p, "x");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_STREQ(e.what(), "cannot write: a FIFO with no reader");
  }
  EXPECT_TRUE(fs::is_fifo(p));
}

TEST(OutputFile, EveryFailedStepLeavesThePreviousVersionAndNamesTheReason) {
  TempFolder dir;
  const fs::path p = dir / "plots.pdf";
  for (const char* step : {"create", "write", "fsync", "close", "rename"}) {
    spit(p, "%PDF good %%EOF");
    FaultGuard guard([step](std::string_view s, const std::string&) { return s == step ? ENOSPC : 0; });
    try {
      write_output_file(p, "%PDF truncated");
      FAIL() << step;
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.file(), p.string());
      const std::string expected = std::string("cannot write (") + step + " " + p.string() + ".tmp): No space left on device";
      EXPECT_EQ(e.what(), expected);
    }
    EXPECT_EQ(slurp(p), "%PDF good %%EOF") << step;
    EXPECT_EQ(count_entries(dir.path()), 1) << step;
  }
}

TEST(OutputFile, UnwritablePlacesNameTheReason) {
  try {
    write_output_file("/dev/null/out.json", "{}");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write (create /dev/null/out.json.tmp): Not a directory");
  }
  TempFolder dir;
  try {
    write_output_file(dir / "missing/out.json", "{}");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
  }
}

TEST(OutputFile, ADescriptorIsWrittenDirectly) {
  TempFolder dir;
  const fs::path p = dir / "fd.txt";
  const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  OutputFile out(OutputFile::Descriptor{fd, "standard output"});
  EXPECT_TRUE(out.direct());
  out.write("LISTING\n");
  out.commit();
  EXPECT_EQ(slurp(p), "LISTING\n");
}

TEST(OutputFile, AFolderOrALinkToOneIsRefusedAtOnce) {
  TempFolder dir;
  fs::create_directory(dir / "folder.lst");
  fs::create_directory_symlink("folder.lst", dir / "link.lst");
  for (const char* name : {"folder.lst", "link.lst"}) {
    try {
      OutputFile out((dir / name).string());
      FAIL() << name;
    } catch (const DataFileError& e) {
      EXPECT_EQ(std::string(e.what()), "cannot write: Is a directory") << name;
    }
    EXPECT_NO_THROW(check_output_path((dir / "new.lst").string()));
    EXPECT_THROW(check_output_path((dir / name).string()), DataFileError) << name;
  }
  EXPECT_EQ(count_entries(dir.path()), 2);  // no temporary beside either
  EXPECT_TRUE(fs::is_empty(dir / "folder.lst"));
}

TEST(OutputFile, ANameWithNoRoomForTmpGetsAShortTemporaryAndATooLongOneIsRefused) {
  TempFolder dir;
  const long name_max = ::pathconf(dir.str().c_str(), _PC_NAME_MAX);
  if (name_max <= 4) GTEST_SKIP() << "no NAME_MAX for this file system";
  const std::string longest(static_cast<std::size_t>(name_max), 'n');  // fits; longest + ".tmp" does not
  write_output_file(dir / longest, "first\n");
  write_output_file(dir / longest, "second\n");
  EXPECT_EQ(slurp(dir / longest), "second\n");
  EXPECT_EQ(count_entries(dir.path()), 1);
  const fs::path too_long = dir / (longest + "x");
  try {
    write_output_file(too_long, "{}");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write (create " + too_long.string() + "): File name too long");
  }
  EXPECT_EQ(count_entries(dir.path()), 1);
}

TEST(OutputFile, AnOutputFolderIsCheckedWithoutCreatingIt) {
  TempFolder dir;
  bool exists = true;
  EXPECT_EQ(output_folder_error((dir / "new/deeper").string(), exists), 0);
  EXPECT_FALSE(exists);
  EXPECT_EQ(output_folder_error(dir.str(), exists), 0);
  EXPECT_TRUE(exists);
  spit(dir / "file", "x");
  EXPECT_EQ(output_folder_error((dir / "file/sub").string(), exists), ENOTDIR);
  fs::create_symlink("missing", dir / "dangling");  // create_directories would fail on it at the end
  EXPECT_EQ(output_folder_error((dir / "dangling").string(), exists), ENOENT);
  EXPECT_FALSE(exists);
  EXPECT_EQ(count_entries(dir.path()), 2);
}

TEST(OutputFile, AnOutputFolderIsMadeOrItsReasonGiven) {
  TempFolder dir;
  create_output_folder((dir / "a/b").string(), "study folder");
  create_output_folder((dir / "a/b").string(), "study folder");  // already there: fine
  EXPECT_TRUE(fs::is_directory(dir / "a/b"));
  spit(dir / "file", "x");
  fs::create_symlink("missing", dir / "dangling");
  const auto reason = [&](const std::string& name) {
    try {
      create_output_folder((dir / name).string(), "study folder");
    } catch (const DataFileError& e) {
      return std::string(e.what());
    }
    return std::string("made");
  };
  EXPECT_EQ(reason("file/sub"), "cannot create the study folder: Not a directory");
  EXPECT_EQ(reason("file"), "cannot create the study folder: Not a directory");
  EXPECT_EQ(reason("dangling"), "cannot create the study folder: it is a symbolic link to a missing folder");
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(OutputFile, AReadOnlyFileIsRefusedNotReplaced) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write any file";
  TempFolder dir;
  const fs::path p = dir / "golden.lst";
  spit(p, "KEEP\n");
  ASSERT_EQ(::chmod(p.c_str(), 0444), 0);
  try {
    write_output_file(p, "new\n");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write (open " + p.string() + "): Permission denied");
  }
  EXPECT_EQ(slurp(p), "KEEP\n");
  EXPECT_EQ(count_entries(dir.path()), 1);
}

// A child process with a listing and a JSON in flight raises `sig`: how it ended.
int child_interrupted_by(int sig, const fs::path& folder, bool ignored) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (ignored) ::signal(sig, SIG_IGN);
    remove_temporaries_on_signals();
    OutputFile listing((folder / "run.lst").string());
    OutputFile json((folder / "run.json").string());
    listing.write("half a listing");
    ::raise(sig);
    ::_exit(7);  // the signal was ignored: no destructor runs, so the temporaries stay
  }
  int status = 0;
  if (child < 0 || ::waitpid(child, &status, 0) != child) return -1;
  return status;
}

TEST(OutputFile, ASignalRemovesTheTemporariesInFlightAndEndsTheProcessByIt) {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    TempFolder dir;
    spit(dir / "run.lst", "previous listing\n");
    const int status = child_interrupted_by(sig, dir.path(), false);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << sig << ": status " << status;
    EXPECT_EQ(slurp(dir / "run.lst"), "previous listing\n") << sig;
    EXPECT_EQ(count_entries(dir.path()), 1) << sig;
  }
  // A signal ignored before (nohup, a background job's SIGINT) stays ignored.
  TempFolder dir;
  const int status = child_interrupted_by(SIGHUP, dir.path(), true);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 7) << status;
  EXPECT_TRUE(fs::exists(dir / "run.lst.tmp"));
}

}  // namespace
}  // namespace dynalist::core
