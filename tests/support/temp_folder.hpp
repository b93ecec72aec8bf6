// A fresh, uniquely named folder under the system temp folder, removed by the
// destructor. ctest runs tests in parallel processes: a fixed path shared by
// two tests is a race.
#pragma once
#include <filesystem>
#include <string>

namespace dynalist::testing {

class TempFolder {
 public:
  explicit TempFolder(const std::string &prefix = "dynalist");
  ~TempFolder();
  TempFolder(const TempFolder &) = delete;
  TempFolder &operator=(const TempFolder &) = delete;
  const std::filesystem::path &path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::filesystem::path operator/(const std::string &name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace dynalist::testing
