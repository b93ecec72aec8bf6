// JSON text in pieces (include/dynalist/report/json_text.hpp): nlohmann's pretty-printing rules,
// written into a fixed buffer that is handed on whenever it fills.
#include "dynalist/report/json_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>

namespace dynalist::report {
namespace {

using Json = nlohmann::json;

class JsonText {
 public:
  JsonText(int indent, const std::function<void(std::string_view)>& sink) : indent_(indent), sink_(sink) {
    buffer_.reserve(kPiece + 4096);
  }

  void value(const Json& j, std::size_t depth) {
    if (buffer_.size() >= kPiece) flush();
    switch (j.type()) {
      case Json::value_t::object:
        container(j.get_ref<const Json::object_t&>(), '{', '}', depth, [&](const auto& member) {
          string(member.first);
          buffer_.append(pretty() ? ": " : ":");
          value(member.second, depth + 1);
        });
        return;
      case Json::value_t::array:
        container(j.get_ref<const Json::array_t&>(), '[', ']', depth,
                  [&](const Json& element) { value(element, depth + 1); });
        return;
      case Json::value_t::string:
        string(j.get_ref<const std::string&>());
        return;
      case Json::value_t::boolean:
        buffer_.append(j.get<bool>() ? "true" : "false");
        return;
      case Json::value_t::number_integer:
        integer(j.get<std::int64_t>());
        return;
      case Json::value_t::number_unsigned:
        integer(j.get<std::uint64_t>());
        return;
      case Json::value_t::number_float:
        number(j.get<double>());
        return;
      case Json::value_t::binary:
        binary(j.get_binary(), depth);
        return;
      case Json::value_t::discarded:
        buffer_.append("<discarded>");
        return;
      case Json::value_t::null:
        buffer_.append("null");
        return;
    }
  }

  void flush() {
    if (!buffer_.empty()) sink_(buffer_);
    buffer_.clear();
  }

 private:
  static constexpr std::size_t kPiece = 64 * 1024;

  bool pretty() const { return indent_ >= 0; }

  // An object or array: "{}" or "[]" when empty, else each element on its own line one level in.
  template <class Elements, class Write>
  void container(const Elements& elements, char open, char close, std::size_t depth, const Write& write) {
    buffer_.push_back(open);
    if (!elements.empty()) {
      bool first = true;
      for (const auto& element : elements) {
        if (!first) buffer_.push_back(',');
        first = false;
        newline(depth + 1);
        write(element);
      }
      newline(depth);
    }
    buffer_.push_back(close);
  }

  void newline(std::size_t depth) {
    if (!pretty()) return;
    buffer_.push_back('\n');
    buffer_.append(depth * static_cast<std::size_t>(indent_), ' ');
  }

  template <class Int>
  void integer(Int v) {
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, v).ptr;
    buffer_.append(digits, static_cast<std::size_t>(end - digits));
  }

  // As dump: null for a non-finite number, else nlohmann's Grisu2 digits.
  void number(double v) {
    if (!std::isfinite(v)) {
      buffer_.append("null");
      return;
    }
    char digits[64];
    const char* end = nlohmann::detail::to_chars(digits, digits + sizeof digits, v);
    buffer_.append(digits, static_cast<std::size_t>(end - digits));
  }

  // Plain printable ASCII is written as it is; anything else (quotes, backslashes, control
  // characters, UTF-8, invalid bytes to replace) through nlohmann's own escaping.
  void string(const std::string& s) {
    for (const char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u >= 0x80 || c == '"' || c == '\\') {
        buffer_.append(Json(s).dump(-1, ' ', false, Json::error_handler_t::replace));
        return;
      }
    }
    buffer_.push_back('"');
    buffer_.append(s);
    buffer_.push_back('"');
  }

  void binary(const Json::binary_t& b, std::size_t depth) {
    buffer_.append(pretty() ? "{" : "{\"bytes\":[");
    if (pretty()) {
      newline(depth + 1);
      buffer_.append("\"bytes\": [");
    }
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (i > 0) buffer_.append(pretty() ? ", " : ",");
      integer(b[i]);
    }
    buffer_.append(pretty() ? "]," : "],\"subtype\":");
    if (pretty()) {
      newline(depth + 1);
      buffer_.append("\"subtype\": ");
    }
    if (b.has_subtype())
      integer(b.subtype());
    else
      buffer_.append("null");
    newline(depth);
    buffer_.push_back('}');
  }

  int indent_;
  const std::function<void(std::string_view)>& sink_;
  std::string buffer_;
};

}  // namespace

void write_json_text(const nlohmann::json& j, int indent, const std::function<void(std::string_view)>& sink) {
  JsonText text(indent, sink);
  text.value(j, 0);
  text.flush();
}

}  // namespace dynalist::report
