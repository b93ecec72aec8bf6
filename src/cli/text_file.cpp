#include "dynalist/cli/text_file.hpp"

#include <filesystem>
#include <fstream>

#include "dynalist/core/error.hpp"

namespace dynalist::cli {

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw DataFileError(path, "cannot create " + tmp);
    f << text;
    f.flush();
    if (!f) throw DataFileError(path, "write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw DataFileError(path, "cannot rename the temporary file into place");
  }
}

}  // namespace dynalist::cli
