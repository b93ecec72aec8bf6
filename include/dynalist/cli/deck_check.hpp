// --check: every check of a deck that needs no tape, so that a deck that passes fails a run only
// for numerical or data-file reasons (or for what only the tapes hold, docs/errors.md "--check").
// Reading the deck has already checked its syntax and values.
#pragma once
#include "dynalist/cli/options.hpp"
#include "dynalist/datafile/file_system.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// Follows the cases in deck order as a run would, without solving anything or writing a tape:
// the size guards and (options.strict_limits) the 1976 limits; each Segment 1 component built
// (COMPO, COMGEN, TRAIN checks) and not already on the C.D.F.; the order of the segments (a
// Segment 2 or 3 needs a C.D.F.: an earlier Segment 1 or TAPE10; a Segment 4 needs an M.D.F.:
// an earlier Segment 3, a Segment 1 with free coordinates, or TAPE12); EDITT (all but its mode
// numbers against the modes, which are not solved) and SYN's PRENAM against the components on
// the C.D.F. (those the cases make, and the names on TAPE10 when the tapes folder holds one);
// SYN's counts, and, when every component on the C.D.F. was built by
// the deck, the whole synthesis request (G, KDEP); SHAKE as Segment 4 reads it, LAXLE and LOOK
// against NUNCOT when the system was synthesised by the deck. Throws InputError at the card.
void check_deck(const deck::Deck& deck, const Options& options, datafile::FileSystem& fs);

}  // namespace dynalist::cli
