// The JSON of a run (nlohmann::json dumped with error_handler_t::replace) and the plots
// (core::valid_utf8) must show a deck's invalid bytes the same way: both are checked here on
// random byte strings rich in lead and continuation bytes.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "dynalist/core/utf8.hpp"

namespace dynalist::report {
namespace {

std::string dumped_string(const std::string& s) {
  const std::string d = nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  return d.substr(1, d.size() - 2);  // without the quotes
}

TEST(JsonUtf8, TheJsonReplacesInvalidBytesAsThePlotsDo) {
  std::mt19937 rng(18);
  // Printable ASCII other than the two characters JSON escapes, and every byte from 0x80 up.
  std::uniform_int_distribution<int> pick(0, 0x5d + 0x80 - 1);
  for (int trial = 0; trial < 20000; ++trial) {
    std::string s(static_cast<std::size_t>(trial % 9), ' ');
    for (char& c : s) {
      int v = pick(rng);
      v = v < 0x5d ? 0x20 + v : 0x80 + (v - 0x5d);
      if (v == '"' || v == '\\') v = 'x';
      c = static_cast<char>(v);
    }
    ASSERT_EQ(dumped_string(s), core::valid_utf8(s)) << "trial " << trial;
  }
}

TEST(JsonUtf8, ALatinOneTitleParsesBackWithAReplacementCharacter) {
  const std::string text = nlohmann::json({{"title", "CAF\xC9 TITLE"}}).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  EXPECT_EQ(nlohmann::json::parse(text).at("title").get<std::string>(), "CAF\xEF\xBF\xBD TITLE");
}

}  // namespace
}  // namespace dynalist::report
