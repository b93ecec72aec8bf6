// libFuzzer target: the M.D.F. decoder on arbitrary bytes. A DataFileError is the decoder
// refusing a bad file; any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<unsigned char> bytes(data, data + size);
  try {
    (void)dynalist::datafile::decode_mdf(bytes, "TAPE");
  } catch (const dynalist::DataFileError&) {
    // expected for most inputs
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mdf_fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
