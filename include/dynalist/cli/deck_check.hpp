// --check: every check of a deck that needs no tape, so that a deck that passes fails a run only
// for numerical or data-file reasons (docs/errors.md).
// Reading the deck has already checked its syntax and values.
#pragma once
#include "dynalist/cli/options.hpp"
#include "dynalist/datafile/file_system.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// Follows the cases in deck order as a run would, without solving anything or writing a tape:
// the size guards and (options.strict_limits) the 1976 limits, the system's (NCTOTS, NUNCOT,
// NCOLT, NFREQ x NCOLT) from the sizes of the components and the modes each has on the C.D.F.;
// each Segment 1 component built (COMPO, COMGEN, TRAIN checks) and not already on the C.D.F.;
// the order of the segments (a Segment 2 or 3 needs a C.D.F.: an earlier Segment 1 or TAPE10;
// a Segment 4 needs an M.D.F.: an earlier Segment 3, a Segment 1 with free coordinates, or
// TAPE12); EDITT against the components on the C.D.F. (those the cases make, and those of a
// TAPE10 in the tapes folder), its mode numbers against the number of modes each has (2 NFREE
// from Segment 1, what an earlier EDITT kept, the count on TAPE10); the whole SYN request (G,
// KDEP, Section 2.3); SHAKE as Segment 4 reads it, LAXLE and LOOK against NUNCOT of the M.D.F.
// it reads (the deck's own, or TAPE12). Throws InputError at the card.
void check_deck(const deck::Deck& deck, const Options& options, datafile::FileSystem& fs);

}  // namespace dynalist::cli
