// write_behind: queued writes read back from memory, land in call order, and a failed write stops
// the queue and is thrown again by every later call.
#include <gtest/gtest.h>

#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/file_system.hpp"
#include "temp_folder.hpp"

namespace dynalist::datafile {
namespace {

using Bytes = std::vector<unsigned char>;

// In-memory files whose writes wait at a gate until the test opens it; one path can be made to fail.
struct GatedState {
  std::mutex mutex;
  std::condition_variable opened;
  bool open = false;
  std::map<std::string, Bytes> files;
  std::vector<std::string> written;  // paths in the order they landed
  std::string failing_path;
};

class GatedFileSystem final : public FileSystem {
 public:
  explicit GatedFileSystem(GatedState& s) : s_(s) {}
  bool exists(const std::string& path) override {
    std::lock_guard<std::mutex> lock(s_.mutex);
    return s_.files.count(path) != 0;
  }
  Bytes read(const std::string& path) override {
    std::lock_guard<std::mutex> lock(s_.mutex);
    const auto it = s_.files.find(path);
    if (it == s_.files.end()) throw DataFileError(path, "missing (no such file)");
    return it->second;
  }
  void write_atomic(const std::string& path, const Bytes& bytes) override {
    std::unique_lock<std::mutex> lock(s_.mutex);
    s_.opened.wait(lock, [this] { return s_.open; });
    if (path == s_.failing_path) throw DataFileError(path, "cannot write (fsync " + path + ".tmp): I/O error");
    s_.files[path] = bytes;
    s_.written.push_back(path);
  }
  void create_folder(const std::string&) override {}

 private:
  GatedState& s_;
};

void open_gate(GatedState& s) {
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.open = true;
  }
  s.opened.notify_all();
}

TEST(WriteBehind, QueuedWritesReadFromMemoryAndLandInOrder) {
  GatedState state;
  auto fs = write_behind(std::make_unique<GatedFileSystem>(state));
  fs->write_atomic("TAPE11", Bytes{1});
  fs->write_atomic_owned("TAPE10", Bytes{2});  // bytes handed over join the same queue
  fs->write_atomic("TAPE11", Bytes{3});
  // Nothing has landed (the gate is shut), yet the run sees its own writes, the newest one.
  EXPECT_TRUE(fs->exists("TAPE11"));
  EXPECT_EQ(fs->read("TAPE11"), Bytes{3});
  EXPECT_EQ(fs->read("TAPE10"), Bytes{2});
  EXPECT_FALSE(fs->exists("TAPE12"));
  EXPECT_THROW((void)fs->read("TAPE12"), DataFileError);
  {
    std::lock_guard<std::mutex> lock(state.mutex);
    EXPECT_TRUE(state.written.empty());
  }
  open_gate(state);
  fs->flush();
  EXPECT_EQ(state.written, (std::vector<std::string>{"TAPE11", "TAPE10", "TAPE11"}));
  EXPECT_EQ(state.files["TAPE11"], Bytes{3});
  EXPECT_EQ(fs->read("TAPE11"), Bytes{3});  // now from the inner file system
}

TEST(WriteBehind, AFailedWriteDropsTheRestAndIsThrownByEveryLaterCall) {
  GatedState state;
  state.failing_path = "TAPE10";
  auto fs = write_behind(std::make_unique<GatedFileSystem>(state));
  fs->write_atomic("TAPE11", Bytes{1});
  fs->write_atomic("TAPE10", Bytes{2});
  fs->write_atomic("TAPE12", Bytes{3});
  open_gate(state);
  for (int call = 0; call < 2; ++call) {
    try {
      fs->flush();
      FAIL() << "flush did not throw";
    } catch (const DataFileError& e) {
      EXPECT_EQ(e.file(), "TAPE10");
      EXPECT_NE(std::string(e.what()).find("I/O error"), std::string::npos) << e.what();
    }
  }
  // What is on disk is what a synchronous run stopping at TAPE10 would have left.
  EXPECT_EQ(state.written, std::vector<std::string>{"TAPE11"});
  EXPECT_EQ(state.files.count("TAPE12"), 0u);
  EXPECT_THROW(fs->write_atomic("TAPE12", Bytes{4}), DataFileError);
  EXPECT_THROW((void)fs->read("TAPE11"), DataFileError);
  EXPECT_THROW((void)fs->exists("TAPE11"), DataFileError);
}

TEST(WriteBehind, DestroyingItFinishesTheQueue) {
  GatedState state;
  open_gate(state);
  {
    auto fs = write_behind(std::make_unique<GatedFileSystem>(state));
    for (unsigned char k = 0; k < 20; ++k) fs->write_atomic("TAPE" + std::to_string(k % 3 + 10), Bytes{k});
  }
  EXPECT_EQ(state.written.size(), 20u);
  EXPECT_EQ(state.files["TAPE10"], Bytes{18});
  EXPECT_EQ(state.files["TAPE11"], Bytes{19});
  EXPECT_EQ(state.files["TAPE12"], Bytes{17});
}

TEST(WriteBehind, OverTheRealFileSystem) {
  testing::TempFolder dir;
  auto fs = write_behind(real_file_system());
  const std::string p = dir / "TAPE12";
  fs->write_atomic(p, Bytes{5, 6});
  EXPECT_EQ(fs->read(p), (Bytes{5, 6}));
  fs->flush();
  EXPECT_EQ(testing::slurp(p), (Bytes{5, 6}));
  EXPECT_FALSE(std::filesystem::exists(p + ".tmp"));
  fs->flush();  // nothing queued: returns at once
  fs->write_atomic((dir / "no-such-folder/TAPE10").string(), Bytes{1});
  EXPECT_THROW(fs->flush(), DataFileError);
}

}  // namespace
}  // namespace dynalist::datafile
