// A report::JsonObject as the one tree its text is (the mode vectors, written as text, read back).
#pragma once
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "dynalist/report/json_text.hpp"

namespace dynalist::testing {

inline nlohmann::json parsed(const report::JsonObject& object) {
  std::string text;
  report::write_json_text(object, -1, [&text](std::string_view piece) { text.append(piece); });
  return nlohmann::json::parse(text);
}

}  // namespace dynalist::testing
