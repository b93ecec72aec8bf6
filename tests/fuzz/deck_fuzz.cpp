// libFuzzer target: the deck reader on arbitrary bytes. An InputError is the reader doing its
// job; any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <string>

#include "dynalist/core/error.hpp"
#include "dynalist/deck/deck.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  dynalist::Diagnostics diags;
  try {
    (void)dynalist::deck::parse_deck(text, "fuzz.dat", diags);
  } catch (const dynalist::InputError&) {
    // expected for most inputs
  } catch (const std::exception& e) {
    std::fprintf(stderr, "deck_fuzz: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
