// How much memory a run may use, and sizes as people write them ("512M", "4G") and read them
// ("37.3 GiB"). The run estimates each case's dense matrices before it allocates them and
// refuses a case that cannot fit (cli/memory_estimate.hpp).
#pragma once
#include <optional>
#include <string>
#include <string_view>

namespace dynalist::core {

struct MemoryLimit {
  double bytes = 0;
  std::string source;  // "physical memory", "the address-space limit (RLIMIT_AS)" or "--max-memory"
};

// The lower of the machine's physical memory and the process's address-space limit
// (getrlimit(RLIMIT_AS), when one is set).
MemoryLimit available_memory();

// A size in bytes: a number with an optional K, M, G or T (powers of 1024, upper or lower case,
// an optional trailing B or iB): "1000000", "512M", "1.5G", "4GiB". nullopt when it is not one
// or is not positive and finite.
std::optional<double> parse_size(std::string_view text);

// Bytes as "812 bytes", "3.4 KiB", "37.3 GiB" (three significant digits at most).
std::string format_bytes(double bytes);

}  // namespace dynalist::core
