#include "namelist_cards.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dynalist::deckgen {

std::string fortran_real(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("a deck number must be finite");
  if (v == 0) return "0.";
  char b[40];
  std::snprintf(b, sizeof b, "%.10G", v);
  std::string s = b;
  const auto e = s.find('E');
  std::string mantissa = s.substr(0, e), exponent = e == std::string::npos ? "" : s.substr(e);
  if (mantissa.find('.') == std::string::npos) mantissa += '.';
  // Drop the leading zero as the 1976 decks do (".1", "-.031416").
  if (mantissa.rfind("0.", 0) == 0 && mantissa.size() > 2) mantissa.erase(0, 1);
  if (mantissa.rfind("-0.", 0) == 0 && mantissa.size() > 3) mantissa.erase(1, 1);
  return mantissa + exponent;
}

std::string right(const std::string& text, int width) {
  const auto w = static_cast<std::size_t>(width);
  if (text.size() > w) throw std::invalid_argument("'" + text + "' does not fit a " + std::to_string(width) + "-column field");
  return std::string(w - text.size(), ' ') + text;
}

NamelistCards::NamelistCards(const std::string& group, int width) : width_(width) {
  cards_.push_back(" $" + group + " ");
}

void NamelistCards::item(const std::string& text) {
  const auto limit = static_cast<std::size_t>(width_);
  if (cards_.back().size() + text.size() > limit && cards_.back().size() > 1) cards_.push_back(" ");
  cards_.back() += text;
}

void NamelistCards::new_card() {
  if (cards_.back().size() > 1) cards_.push_back(" ");
}

void NamelistCards::scalar(const std::string& name, const std::string& value) { item(name + "=" + value + ","); }

void NamelistCards::list(const std::string& name, const std::vector<std::string>& values, int first) {
  const auto limit = static_cast<std::size_t>(width_);
  std::size_t k = 0;
  while (k < values.size()) {
    std::string head = name + "(" + std::to_string(first + static_cast<int>(k)) + ")=";
    // A list that fits one card is not split: it moves to the next card whole.
    std::string rest = head;
    for (std::size_t j = k; j < values.size(); ++j) rest += values[j] + ",";
    std::string run = rest.size() + 1 <= limit ? rest : head + values[k] + ",";
    if (cards_.back().size() + run.size() > limit && cards_.back().size() > 1) cards_.push_back(" ");
    cards_.back() += head;
    // As many values as fit on this card; the rest restart on the next one.
    while (k < values.size() && cards_.back().size() + values[k].size() + 1 <= limit) cards_.back() += values[k++] + ",";
    if (k < values.size() && cards_.back().size() == head.size() + 1)
      throw std::invalid_argument("value '" + values[k] + "' is too long for a card");
  }
}

std::string NamelistCards::text() const {
  std::string out;
  for (std::size_t i = 0; i + 1 < cards_.size(); ++i) out += cards_[i] + "\n";
  // "$END" closes the last card, or stands on a card of its own when it would pass the width.
  const std::string& last = cards_.back();
  if (last.size() + 4 <= static_cast<std::size_t>(width_)) return out + last + "$END\n";
  return out + last + "\n $END\n";
}

}  // namespace dynalist::deckgen
