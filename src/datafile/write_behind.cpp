// Tape writes in the background: the run goes on while the temporary file is fsynced and renamed
// (the fsyncs are a large share of a short run's time; docs/performance.md has the measurements).
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>

#include "dynalist/datafile/file_system.hpp"

namespace dynalist::datafile {
namespace {

using Bytes = std::vector<unsigned char>;

class WriteBehindFileSystem final : public FileSystem {
 public:
  explicit WriteBehindFileSystem(std::unique_ptr<FileSystem> inner) : inner_(std::move(inner)) {}

  ~WriteBehindFileSystem() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    work_.notify_one();
    if (worker_.joinable()) worker_.join();
  }

  bool exists(const std::string& path) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      throw_failure();
      if (newest_.count(path)) return true;
    }
    return inner_->exists(path);
  }

  Bytes read(const std::string& path) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      throw_failure();
      const auto it = newest_.find(path);
      if (it != newest_.end()) return *it->second;
    }
    // Not queued, so the worker does not touch this path while it is read.
    return inner_->read(path);
  }

  void write_atomic(const std::string& path, const Bytes& bytes) override {
    queue(path, std::make_shared<const Bytes>(bytes));
  }
  void write_atomic_owned(const std::string& path, Bytes&& bytes) override {
    queue(path, std::make_shared<const Bytes>(std::move(bytes)));
  }

  void create_folder(const std::string& path) override { inner_->create_folder(path); }

  void flush() override {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return queue_.empty(); });
    throw_failure();
  }

 private:
  void queue(const std::string& path, std::shared_ptr<const Bytes> bytes) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      throw_failure();
      // Before queueing: a thread that cannot start throws with nothing queued.
      if (!worker_.joinable()) worker_ = std::thread([this] { drain(); });
      queue_.push_back({path, bytes});
      newest_[path] = bytes;
    }
    work_.notify_one();
  }

  struct Write {
    std::string path;
    std::shared_ptr<const Bytes> bytes;
  };

  void throw_failure() const {
    if (failure_) std::rethrow_exception(failure_);
  }

  // The worker: the queue's front stays queued (and readable from memory) until it is on disk.
  void drain() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      work_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      const Write w = queue_.front();
      lock.unlock();
      std::exception_ptr failed;
      try {
        inner_->write_atomic(w.path, *w.bytes);
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      if (failed) {
        failure_ = failed;
        queue_.clear();
        newest_.clear();
      } else {
        queue_.pop_front();
        const auto it = newest_.find(w.path);
        if (it != newest_.end() && it->second == w.bytes) newest_.erase(it);
      }
      if (queue_.empty()) idle_.notify_all();
    }
  }

  std::unique_ptr<FileSystem> inner_;
  std::mutex mutex_;
  std::condition_variable work_, idle_;
  std::deque<Write> queue_;
  std::map<std::string, std::shared_ptr<const Bytes>> newest_;  // newest queued bytes of each path
  std::exception_ptr failure_;
  bool stopping_ = false;
  std::thread worker_;  // started by the first write: runs that write no tape start no thread
};

}  // namespace

std::unique_ptr<FileSystem> write_behind(std::unique_ptr<FileSystem> inner) {
  return std::make_unique<WriteBehindFileSystem>(std::move(inner));
}

}  // namespace dynalist::datafile
