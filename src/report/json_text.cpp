// JSON text in pieces (include/dynalist/report/json_text.hpp): nlohmann's own serializer, the one
// dump uses, writing into a buffer that is handed on whenever it fills. The serializer lives in
// nlohmann::detail; the public stream operator would do the same but throws on invalid UTF-8
// (a deck title in a legacy code page) where dump's replace handler is wanted.
#include "dynalist/report/json_text.hpp"

#include <memory>
#include <string>

namespace dynalist::report {
namespace {

class PieceWriter final : public nlohmann::detail::output_adapter_protocol<char> {
 public:
  explicit PieceWriter(const std::function<void(std::string_view)>& sink) : sink_(sink) {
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
  static constexpr std::size_t kPiece = 64 * 1024;
  const std::function<void(std::string_view)>& sink_;
  std::string buffer_;
};

}  // namespace

void write_json_text(const nlohmann::json& j, int indent, const std::function<void(std::string_view)>& sink,
                     unsigned depth) {
  auto writer = std::make_shared<PieceWriter>(sink);
  nlohmann::detail::serializer<nlohmann::json> serializer(writer, ' ', nlohmann::json::error_handler_t::replace);
  // As basic_json::dump: a negative indent means no whitespace at all.
  const unsigned step = indent >= 0 ? static_cast<unsigned>(indent) : 0U;
  serializer.dump(j, indent >= 0, false, step, depth * step);
  writer->flush();
}

}  // namespace dynalist::report
