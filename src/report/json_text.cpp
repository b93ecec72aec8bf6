// JSON text in pieces (include/dynalist/report/json_text.hpp): nlohmann's own serializer, the one
// dump uses, writing into a buffer that is handed on whenever it fills. The serializer lives in
// nlohmann::detail; the public stream operator would do the same but throws on invalid UTF-8
// (a deck title in a legacy code page) where dump's replace handler is wanted.
#include "dynalist/report/json_text.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace dynalist::report {
namespace {

constexpr std::size_t kPiece = 64 * 1024;  // the size of the pieces handed to the sink

// As basic_json::dump: a negative indent means no whitespace at all.
unsigned step_of(int indent) { return indent >= 0 ? static_cast<unsigned>(indent) : 0U; }

class PieceWriter final : public nlohmann::detail::output_adapter_protocol<char> {
 public:
  explicit PieceWriter(const JsonSink& sink) : sink_(sink) {
    buffer_.reserve(kPiece + 1024);
  }

  void write_character(char c) override {
    buffer_.push_back(c);
    if (buffer_.size() >= kPiece) flush();
  }
  void write_characters(const char* s, std::size_t length) override {
    buffer_.append(s, length);
    if (buffer_.size() >= kPiece) flush();
  }

  void flush() {
    if (!buffer_.empty()) sink_(buffer_);
    buffer_.clear();
  }

 private:
  const JsonSink& sink_;
  std::string buffer_;
};

}  // namespace

void write_json_text(const nlohmann::json& j, int indent, const JsonSink& sink, unsigned depth) {
  auto writer = std::make_shared<PieceWriter>(sink);
  nlohmann::detail::serializer<nlohmann::json> serializer(writer, ' ', nlohmann::json::error_handler_t::replace);
  serializer.dump(j, indent >= 0, false, step_of(indent), depth * step_of(indent));
  writer->flush();
}

// The serializer's layout of an object: "{", then per member a new line indented one step more,
// the key, ": " and the value, separated by ","; then a new line at the object's own indentation
// and "}" ("{}" when empty; no whitespace at all for a negative indent).
void write_json_text(const JsonObject& object, int indent, const JsonSink& sink, unsigned depth) {
  if (!object.tree.is_object()) throw std::logic_error("write_json_text: a JsonObject's tree must be an object");
  std::vector<const TextMember*> text;
  for (const TextMember& m : object.text) {
    if (object.tree.contains(m.key)) throw std::logic_error("write_json_text: member \"" + m.key + "\" given twice");
    text.push_back(&m);
  }
  std::sort(text.begin(), text.end(), [](const TextMember* a, const TextMember* b) { return a->key < b->key; });
  if (object.tree.empty() && text.empty()) {
    sink("{}");
    return;
  }
  const bool pretty = indent >= 0;
  const std::string inner(pretty ? (depth + 1) * step_of(indent) : 0, ' ');
  bool first = true;
  const auto key = [&](const std::string& name) {
    std::string line = first ? (pretty ? "{\n" : "{") : (pretty ? ",\n" : ",");
    first = false;
    line += inner;
    line += nlohmann::json(name).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    line += pretty ? ": " : ":";
    sink(line);
  };
  auto t = text.begin();
  for (auto it = object.tree.begin(); it != object.tree.end() || t != text.end();) {
    if (t != text.end() && (it == object.tree.end() || (*t)->key < it.key())) {
      key((*t)->key);
      (*t)->write(sink, indent, depth + 1);
      ++t;
    } else {
      key(it.key());
      write_json_text(it.value(), indent, sink, depth + 1);
      ++it;
    }
  }
  sink(pretty ? "\n" + std::string(depth * step_of(indent), ' ') + "}" : std::string("}"));
}

void write_complex_columns(Eigen::Index count, const std::function<CVec(Eigen::Index)>& column, int indent,
                           const JsonSink& sink, unsigned depth) {
  if (count == 0) {
    sink("[]");
    return;
  }
  const bool pretty = indent >= 0;
  const unsigned step = step_of(indent);
  // The line starts of the three levels: a column, a pair, a number.
  const auto start = [&](unsigned level) { return pretty ? "\n" + std::string((depth + level) * step, ' ') : std::string(); };
  const std::string column_start = start(1), pair_start = start(2), number_start = start(3);
  const std::string column_end = start(0) + "]", pair_end = start(1) + "]", number_end = start(2) + "]";
  std::string out;
  out.reserve(kPiece + 1024);
  const auto number = [&out](double v) {
    if (!std::isfinite(v)) {
      out += "null";
      return;
    }
    char buffer[64];  // the serializer's own number buffer size
    out.append(buffer, nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, v));
  };
  out += '[';
  for (Eigen::Index k = 0; k < count; ++k) {
    if (k > 0) out += ',';
    out += column_start;
    const CVec v = column(k);
    if (v.size() == 0) {
      out += "[]";
      continue;
    }
    out += '[';
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i > 0) out += ',';
      out += pair_start;
      out += '[';
      out += number_start;
      number(v(i).real());
      out += ',';
      out += number_start;
      number(v(i).imag());
      out += number_end;
      if (out.size() >= kPiece) {
        sink(out);
        out.clear();
      }
    }
    out += pair_end;
  }
  out += column_end;
  sink(out);
}

}  // namespace dynalist::report
