// The text of a JSON document, written in pieces as it is formed. A long train's JSON is tens of
// megabytes (every mode's u-vector); nlohmann::json::dump forms it in one growing string, whose
// reallocations and first touches cost more than formatting the numbers, and the mode vectors as a
// tree (an array per [re, im] pair) cost more to build than to write: they are written as text
// straight from the matrix (TextMember, write_complex_columns).
#pragma once
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/core/linalg.hpp"

namespace dynalist::report {

using JsonSink = std::function<void(std::string_view)>;

// Hands `sink` the bytes of j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace),
// the same bytes in the same order, in pieces of about 64 KiB (indent < 0: no whitespace).
// It is dump's own serializer writing into a 64 KiB buffer instead of one string. depth: the
// value is written as it would be `depth` levels inside a document (its inner lines indented
// by (depth + 1) * indent; its first line is not indented).
void write_json_text(const nlohmann::json& j, int indent, const JsonSink& sink, unsigned depth = 0);

// A member of an object whose value is written as text from data the caller holds, instead of
// being formed as a tree: write(sink, indent, depth) writes what write_json_text would for the tree.
struct TextMember {
  std::string key;
  std::function<void(const JsonSink&, int indent, unsigned depth)> write;
};

// An object: the members held as a tree, and those written as text (no key in both). Its text is
// that of the one tree holding both, members in key order as nlohmann's objects sort them.
struct JsonObject {
  nlohmann::json tree = nlohmann::json::object();
  std::vector<TextMember> text;
};
void write_json_text(const JsonObject& object, int indent, const JsonSink& sink, unsigned depth = 0);

// The text of the tree [[[re, im], ...] per column] of `count` complex columns, column(k) giving
// column k (a non-finite part is null, as nlohmann writes a NaN or an infinity).
void write_complex_columns(Eigen::Index count, const std::function<CVec(Eigen::Index)>& column, int indent,
                           const JsonSink& sink, unsigned depth);

}  // namespace dynalist::report
