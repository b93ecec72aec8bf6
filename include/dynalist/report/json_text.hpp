// The text of a JSON document, written in pieces as it is formed. A long train's JSON is tens of
// megabytes (every mode's u-vector); nlohmann::json::dump forms it in one growing string, whose
// reallocations and first touches cost more than formatting the numbers.
#pragma once
#include <functional>
#include <string_view>

#include <nlohmann/json.hpp>

namespace dynalist::report {

// Hands `sink` the bytes of j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace),
// the same bytes in the same order, in pieces of about 64 KiB (indent < 0: no whitespace).
// It is dump's own serializer writing into a 64 KiB buffer instead of one string. depth: the
// value is written as it would be `depth` levels inside a document (its inner lines indented
// by (depth + 1) * indent; its first line is not indented).
void write_json_text(const nlohmann::json& j, int indent, const std::function<void(std::string_view)>& sink,
                     unsigned depth = 0);

}  // namespace dynalist::report
