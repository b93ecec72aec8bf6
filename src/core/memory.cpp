#include "dynalist/core/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace dynalist::core {

MemoryLimit available_memory() {
  MemoryLimit limit;
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  limit.bytes = pages > 0 && page_size > 0 ? static_cast<double>(pages) * static_cast<double>(page_size) : HUGE_VAL;
  limit.source = "physical memory";
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY && static_cast<double>(as.rlim_cur) < limit.bytes) {
    limit.bytes = static_cast<double>(as.rlim_cur);
    limit.source = "the address-space limit (RLIMIT_AS)";
  }
  return limit;
}

std::optional<double> parse_size(std::string_view text) {
  const std::string s(text);
  if (s.empty() || !(std::isdigit(static_cast<unsigned char>(s[0])) || s[0] == '.')) return std::nullopt;
  char* end = nullptr;
  const double number = std::strtod(s.c_str(), &end);
  std::string unit(end);
  for (char& c : unit) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  double scale = 1;
  if (!unit.empty() && std::string_view("KMGT").find(unit[0]) != std::string_view::npos) {
    for (char u : std::string_view("KMGT")) {
      scale *= 1024;
      if (u == unit[0]) break;
    }
    unit.erase(0, 1);
    if (unit == "IB" || unit == "B") unit.clear();
  } else if (unit == "B") {
    unit.clear();
  }
  const double bytes = number * scale;
  if (!unit.empty() || !std::isfinite(bytes) || !(bytes > 0)) return std::nullopt;
  return bytes;
}

std::string format_bytes(double bytes) {
  const char* units[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  if (!(bytes >= 1024)) return std::to_string(static_cast<long long>(bytes)) + " bytes";
  int k = -1;
  while (bytes >= 1024 && k < 5) {
    bytes /= 1024;
    ++k;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, bytes < 9.995 ? "%.2f %s" : bytes < 99.95 ? "%.1f %s" : "%.0f %s", bytes, units[k]);
  return buf;
}

}  // namespace dynalist::core
