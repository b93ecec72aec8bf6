// Reading the fixed-format cards that follow COMPO (COMGEN, TRAIN) and SHAKE (wheelsets).
// Internal to the deck stage.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/core/limits.hpp"
#include "dynalist/deck/cards.hpp"
#include "dynalist/deck/fixed_inputs.hpp"

namespace dynalist::deck::detail {

// Hands out the next cards of the deck; running out is an InputError that says what was expected.
class CardStream {
 public:
  // `diags` receives the cards' warnings (text outside the fields, blanks inside a number).
  CardStream(const std::vector<Card>& cards, std::size_t& index, const std::string& deck_name, Diagnostics& diags)
      : cards_(cards), index_(index), deck_(deck_name), diags_(diags) {}
  // `what` e.g. "COMGEN nodal u-coordinate"; `remaining` = cards still expected, this one included.
  const Card& take(const std::string& what, long remaining);
  const std::string& deck() const { return deck_; }
  Diagnostics* diags() const { return &diags_; }

 private:
  const std::vector<Card>& cards_;
  std::size_t& index_;
  const std::string& deck_;
  Diagnostics& diags_;
};

ComgenInput read_comgen(CardStream& in, const SizeLimits& limits);
TrainInput read_train(CardStream& in, bool car);
std::vector<WheelsetForceCard> read_wheelset_forces(CardStream& in, long count);

}  // namespace dynalist::deck::detail
