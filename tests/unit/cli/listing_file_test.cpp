// The -o listing file: replaces an old, longer listing whole; a listing never closed leaves the old
// one; devices work; open and write failures name the file and the reason.
#include "dynalist/cli/listing_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>

#include "dynalist/core/error.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

void write_listing(const std::string& path, const std::string& text) {
  ListingFile file(path);
  std::ostream out(&file);
  out << text;
  out.flush();
  file.close();
}

TEST(ListingFile, ReplacesAnOldListingWithoutItsTail) {
  testing::TempFolder dir;
  const std::string path = dir / "sp1.lst";
  write_listing(path, std::string(600000, 'a') + "END\n");  // larger than the 256 KiB buffer
  EXPECT_EQ(testing::read_file(path).size(), 600004u);
  write_listing(path, "SHORT\n");
  EXPECT_EQ(testing::read_file(path), "SHORT\n");
  write_listing(path, "");
  EXPECT_EQ(testing::read_file(path), "");
}

TEST(ListingFile, NotClosedLeavesTheOldListing) {
  testing::TempFolder dir;
  const std::string path = dir / "sp1.lst";
  write_listing(path, "OLD\n");
  {
    ListingFile file(path);
    std::ostream out(&file);
    out << std::string(300000, 'n');
  }
  EXPECT_EQ(testing::read_file(path), "OLD\n");
}

TEST(ListingFile, WritesToADevice) { EXPECT_NO_THROW(write_listing("/dev/null", "ANY TEXT\n")); }

TEST(ListingFile, FailuresNameTheFile) {
  try {
    ListingFile file("/dev/null/sp1.lst");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "/dev/null/sp1.lst");
    EXPECT_STREQ(e.what(), "cannot write (create /dev/null/sp1.lst.tmp): Not a directory");
  }
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  try {
    write_listing("/dev/full", "A LINE\n");
    FAIL();
  } catch (const DataFileError& e) {
    EXPECT_EQ(e.file(), "/dev/full");
    EXPECT_STREQ(e.what(), "cannot write (write /dev/full): No space left on device");
  }
}

}  // namespace
}  // namespace dynalist::cli
