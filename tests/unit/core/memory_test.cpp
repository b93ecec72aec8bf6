#include "dynalist/core/memory.hpp"

#include <gtest/gtest.h>

namespace dynalist::core {
namespace {

TEST(ParseSize, NumbersWithBinarySuffixes) {
  EXPECT_EQ(parse_size("1000000"), 1e6);
  EXPECT_EQ(parse_size("1K"), 1024.0);
  EXPECT_EQ(parse_size("512M"), 512.0 * 1024 * 1024);
  EXPECT_EQ(parse_size("1.5g"), 1.5 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("4GiB"), 4.0 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("2TB"), 2.0 * 1024 * 1024 * 1024 * 1024);
  EXPECT_EQ(parse_size("100B"), 100.0);
  for (const char* bad : {"", "G", "-1G", "0", "12X", "1GG", "nan", "inf", "1e999", " 1G"})
    EXPECT_FALSE(parse_size(bad).has_value()) << bad;
}

TEST(FormatBytes, ThreeSignificantDigits) {
  EXPECT_EQ(format_bytes(608), "608 bytes");
  EXPECT_EQ(format_bytes(2048), "2.00 KiB");
  EXPECT_EQ(format_bytes(195.0 * 1024 * 1024), "195 MiB");
  EXPECT_EQ(format_bytes(2.62e12), "2.38 TiB");
  EXPECT_EQ(format_bytes(8.0 * 1024 * 1024 * 1024), "8.00 GiB");
}

// The address-space limit as the source is checked in a child process under `ulimit -v`
// (tests/regression/memory_limit_test.cpp): lowering it here would starve this process.
TEST(AvailableMemory, PhysicalMemoryWithoutALimit) {
  const MemoryLimit limit = available_memory();
  EXPECT_GT(limit.bytes, 0);
  EXPECT_TRUE(limit.source == "physical memory" || limit.source == "the address-space limit (RLIMIT_AS)") << limit.source;
}

}  // namespace
}  // namespace dynalist::core
