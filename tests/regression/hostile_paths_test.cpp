// Whole runs under hostile paths and failing disks: links and FIFOs planted at the temporaries'
// names, a device as the JSON target, a full disk under the listing, JSON and PDF, a run refused
// by the lock, standard output on /dev/full, a run killed while it writes. Nothing outside the
// outputs is touched and the previous version of every output survives a failed, refused or
// interrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <thread>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "dynalist/cli/run.hpp"
#include "dynalist/core/output_file.hpp"
#include "run_support.hpp"

namespace dynalist::testing {
namespace {

namespace fs = std::filesystem;

const std::string kSample1 = std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat";

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// dynalist ARGS in this process (so a write fault can be injected); stdout and stderr together.
int run_in_process(std::vector<std::string> args, std::string& output) {
  args.insert(args.begin(), "dynalist");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out;
  const int status = cli::run(static_cast<int>(argv.size()), argv.data(), out, out);
  output = out.str();
  return status;
}

struct FaultGuard {
  explicit FaultGuard(core::OutputFault f) { core::set_output_fault_for_testing(std::move(f)); }
  ~FaultGuard() { core::set_output_fault_for_testing({}); }
};

// ENOSPC for every write to a temporary of `target` (a full disk under that one output).
core::OutputFault full_disk_for(const fs::path& target) {
  return [prefix = target.string() + ".tmp"](std::string_view step, const std::string& file) {
    return step == "write" && file.rfind(prefix, 0) == 0 ? ENOSPC : 0;
  };
}

TEST(HostilePaths, LinksPlantedAtTheTapeTemporariesAreNotFollowed) {
  TempFolder dir("hostile_links");
  const fs::path tapes = dir / "tapes";
  fs::create_directories(tapes);
  spit(dir / "victim", "PRECIOUS\n");
  for (const char* tape : {"TAPE10", "TAPE11", "TAPE12"}) fs::create_symlink(dir / "victim", tapes / (std::string(tape) + ".tmp"));
  fs::create_symlink(dir / "victim", dir / "sample1.json.tmp");
  const DeckRun r = run_deck(kSample1, tapes, dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(read_file((dir / "victim").string()), "PRECIOUS\n");
  for (const char* tape : {"TAPE10", "TAPE11", "TAPE12"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(tapes / tape))) << tape;
    EXPECT_TRUE(fs::is_symlink(tapes / (std::string(tape) + ".tmp"))) << tape;
  }
  EXPECT_NE(fs::file_size(tapes / "TAPE10"), fs::file_size(tapes / "TAPE12"));
  EXPECT_EQ(r.json.at("status"), 0);
}

TEST(HostilePaths, FifosPlantedAtTheTemporariesDoNotHang) {
  TempFolder dir("hostile_fifos");
  const fs::path tapes = dir / "tapes";
  fs::create_directories(tapes);
  ASSERT_EQ(::mkfifo((tapes / "TAPE12.tmp").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "sample1.lst.tmp").c_str(), 0600), 0);
  const DeckRun r = run_deck(kSample1, tapes, dir.path());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::is_fifo(tapes / "TAPE12.tmp"));
  EXPECT_TRUE(fs::is_regular_file(tapes / "TAPE12"));
}

// Segment 1 writes TAPE10: a FIFO there is written to directly (never replaced), and with no
// reader that is an error at once, not a hang.
TEST(HostilePaths, AFifoAsATapeIsAnErrorNotAHang) {
  TempFolder dir("hostile_fifo_tape");
  const fs::path tapes = dir / "tapes";
  fs::create_directories(tapes);
  ASSERT_EQ(::mkfifo((tapes / "TAPE10").c_str(), 0600), 0);
  const DeckRun r = run_deck(kSample1, tapes, dir.path());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("TAPE10: error: cannot write: a FIFO with no reader"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(tapes / "TAPE10"));
}

TEST(HostilePaths, ADeviceAsTheJsonTargetIsNeverReplaced) {
  TempFolder dir("hostile_device");
  const fs::path device = dir / "null";
  if (::mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
    GTEST_SKIP() << "mknod needs root: " << std::strerror(errno);
  std::string output;
  const int status = run_in_process({"--no-plots", "--tapes", (dir / "t").string(), "-o", (dir / "sp1.lst").string(),
                                     "--json", device.string(), kSample1},
                                    output);
  EXPECT_EQ(status, 0) << output;
  EXPECT_TRUE(fs::is_character_file(device));
}

TEST(HostilePaths, AFullDiskLeavesThePreviousListingJsonAndPdf) {
  TempFolder dir("hostile_full");
  const fs::path lst = dir / "sp1.lst", js = dir / "sp1.json", pdf = dir / "sp1.pdf";
  std::string output;
  const std::vector<std::string> args = {"--tapes", (dir / "t").string(), "-o", lst.string(), "--json", js.string(),
                                         "--plots", pdf.string(), kSample1};
  ASSERT_EQ(run_in_process(args, output), 0) << output;
  ASSERT_NE(read_file(pdf.string()).find("%%EOF"), std::string::npos);
  for (const fs::path& full : {lst, js, pdf}) {
    const std::string before = read_file(full.string());
    FaultGuard guard(full_disk_for(full));
    EXPECT_EQ(run_in_process(args, output), 2) << full;
    EXPECT_NE(output.find(full.string() + ": error: cannot write (write " + full.string() + ".tmp): No space left on device"),
              std::string::npos)
        << output;
    // The output that could not be written is the previous one; the JSON, when written, records the error.
    EXPECT_TRUE(read_file(full.string()) == before) << full;
    if (full != js) {
      EXPECT_EQ(nlohmann::json::parse(read_file(js.string())).at("status"), 2);
    }
    EXPECT_FALSE(fs::exists(full.string() + ".tmp"));
  }
}

TEST(HostilePaths, ARunRefusedByTheLockLeavesTheListingAndTheJson) {
  TempFolder dir("hostile_lock");
  const fs::path tapes = dir / "tapes";
  const DeckRun first = run_deck(kSample1, tapes, dir.path());
  ASSERT_EQ(first.status, 0) << first.output;
  const int fd = ::open((tapes / ".dynalist.lock").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  const DeckRun refused = run_deck(kSample1, tapes, dir.path());
  ::close(fd);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("in use by another dynalist run"), std::string::npos) << refused.output;
  EXPECT_EQ(refused.listing, first.listing);
  EXPECT_EQ(refused.json, first.json) << "the refused run replaced the JSON";
}

TEST(HostilePaths, StandardOutputOnDevFullIsAWriteError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  TempFolder dir("hostile_stdout");
  std::string output;
  // In a subshell: run_command adds its own 2>&1 after the command.
  const int status = run_command("(cd " + dir.str() + " && " + DYNALIST_BINARY + " --no-plots " + kSample1 +
                                     " 2>&1 >/dev/full)",
                                 output);
  EXPECT_EQ(status, 2) << output;
  EXPECT_NE(output.find("standard output: error: cannot write (write standard output): No space left on device"),
            std::string::npos)
      << output;
  const int closed = run_command("(cd " + dir.str() + " && " + DYNALIST_BINARY + " --no-plots " + kSample1 + " 2>&1 >&-)",
                                 output);
  EXPECT_EQ(closed, 2) << output;
  EXPECT_NE(output.find("Bad file descriptor"), std::string::npos) << output;
}

// A two-car train with its JSON going to a FIFO that is opened but never read: the run blocks in
// a JSON write once the pipe is full (the train's JSON is half a megabyte, the writer's buffer a
// quarter), with the listing's temporary open, and SIGTERM ends it there. The temporaries go, the
// previous listing stays.
TEST(HostilePaths, ARunKilledWhileItWritesLeavesNoTemporaryAndThePreviousListing) {
  TempFolder dir("hostile_killed");
  const std::string deck = (dir / "train2.dat").string();
  std::string output;
  ASSERT_EQ(run_command(std::string(DYNALIST_BINARY) + " train-deck --cars 2 -o " + deck, output), 0) << output;
  spit(dir / "train2.lst", "PREVIOUS LISTING\n");
  const fs::path fifo = dir / "train2.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);  // holds the FIFO open, reads nothing
  ASSERT_GE(reader, 0) << std::strerror(errno);
  const std::string tapes = (dir / "tapes").string(), listing = (dir / "train2.lst").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(DYNALIST_BINARY, "dynalist", "--quiet", "--no-plots", "--tapes", tapes.c_str(), "-o", listing.c_str(),
            "--json", fifo.c_str(), deck.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Until the pipe is full: the run is then blocked inside its JSON write. The run takes well
  // under a second; the wait allows a minute for a loaded machine or a sanitized build.
  const int capacity = ::fcntl(reader, F_GETPIPE_SZ);
  ASSERT_GT(capacity, 0) << std::strerror(errno);
  bool blocked = false;
  for (int waited = 0; waited < 6000 && !blocked; ++waited) {
    int queued = 0;
    blocked = fs::exists(dir / "train2.lst.tmp") && ::ioctl(reader, FIONREAD, &queued) == 0 && queued >= capacity;
    if (!blocked) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_TRUE(blocked) << "the run never filled the pipe";
  ::kill(child, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ::close(reader);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(read_file(listing), "PREVIOUS LISTING\n");
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
}

}  // namespace
}  // namespace dynalist::testing
