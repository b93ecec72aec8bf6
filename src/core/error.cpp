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

std::string InputError::formatted() const { return to_string(loc_) + ": error: " + what(); }
std::string DataFileError::formatted() const { return file_ + ": error: " + what(); }
std::string NumericalError::formatted() const { return subject_ + ": error: " + what(); }

std::string format(const Diagnostic& d) {
  std::string where = !d.loc.deck.empty() || d.loc.card > 0 ? to_string(d.loc) : d.subject;
  const char* sev = d.severity == Diagnostic::Severity::note ? "note" : "warning";
  return (where.empty() ? std::string() : where + ": ") + sev + ": " + d.message;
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
