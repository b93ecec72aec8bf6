#include "dynalist/core/error.hpp"

namespace dynalist {

std::string to_string(const SourceLoc& loc) {
  std::string s = loc.deck.empty() ? std::string("<input>") : loc.deck;
  if (loc.card > 0) {
    s += ":" + std::to_string(loc.card);
    if (loc.column > 0) s += ":" + std::to_string(loc.column);
  }
  return s;
}

namespace {

// A message as it is printed: a control character that a deck's text or a file's name brought
// in (an escape sequence, a bell, a carriage return that would overwrite the line) is shown as
// \xHH, so that a message can neither drive the terminal nor hide part of itself. Line feeds
// (between the lines of a message) and tabs stay; other bytes, UTF-8 or not, are as they are.
std::string printable(const std::string& text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if ((byte < 0x20 && ch != '\n' && ch != '\t') || byte == 0x7f) {
      out += "\\x";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xf];
    } else {
      out += ch;
    }
  }
  return out;
}

}  // namespace

std::string InputError::formatted() const { return printable(to_string(loc_) + ": error: " + what()); }
std::string DataFileError::formatted() const { return printable(file_ + ": error: " + what()); }
std::string NumericalError::formatted() const { return printable(subject_ + ": error: " + what()); }

std::string format(const Diagnostic& d) {
  std::string where = !d.loc.deck.empty() || d.loc.card > 0 ? to_string(d.loc) : d.subject;
  const char* sev = d.severity == Diagnostic::Severity::note ? "note" : "warning";
  return printable((where.empty() ? std::string() : where + ": ") + sev + ": " + d.message);
}

void Diagnostics::warn(SourceLoc loc, std::string message) {
  items_.push_back({Diagnostic::Severity::warning, std::move(loc), {}, std::move(message)});
}
void Diagnostics::warn(std::string subject, std::string message) {
  items_.push_back({Diagnostic::Severity::warning, {}, std::move(subject), std::move(message)});
}
void Diagnostics::note(SourceLoc loc, std::string message) {
  items_.push_back({Diagnostic::Severity::note, std::move(loc), {}, std::move(message)});
}
std::size_t Diagnostics::warning_count() const {
  std::size_t n = 0;
  for (const auto& d : items_) n += d.severity == Diagnostic::Severity::warning;
  return n;
}

}  // namespace dynalist
