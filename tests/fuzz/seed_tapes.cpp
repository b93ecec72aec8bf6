// Writes encoded tapes (a C.D.F. and an M.D.F. from the datafile tests' sample data) into the
// folder given as argv[1], as seed corpus for cdf_fuzz and mdf_fuzz.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "dynalist/datafile/format.hpp"
#include "unit/datafile/sample_data.hpp"

namespace {
bool write(const std::string& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: seed_tapes FOLDER\n");
    return 2;
  }
  using namespace dynalist;
  const std::string dir = argv[1];
  bool ok = write(dir + "/cdf_sample", datafile::encode(datafile::testing::sample_cdf())) &&
            write(dir + "/cdf_empty", datafile::encode(datafile::ComponentDataFile{})) &&
            write(dir + "/mdf_sample", datafile::encode(datafile::testing::sample_mdf())) &&
            write(dir + "/mdf_empty", datafile::encode(solve::ModalData{}));
  return ok ? 0 : 1;
}
