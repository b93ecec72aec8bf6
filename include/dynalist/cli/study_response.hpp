// The response RMS `dynalist study --look U --at-speed V` adds to each grid point: the deck's
// Segment 4 case run in memory on the system of the point's Segment 1-3 cases at speed V, with
// the request and solver code of Segment 4 (request::shake_request, solve::compute_response).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// The Segment 4 case whose response a study reports: the first NTYPE=4 case after the deck's last
// NTYPE=3 case, before any later Segment 1 case with NFREE > 0 (which would leave a component's
// M.D.F. in place of the system's). Throws InputError naming the deck when there is none.
std::size_t study_response_case(const deck::Deck& deck);

// Which RMS that case computes for its LOOK coordinates: "psd" (NPSD, the RMS of the response
// PSD up to FLIM) when it has random input, else "periodic" (NFOUR, the RMS about equilibrium of
// the periodic response). Throws InputError at its SHAKE group when it computes neither.
std::string study_rms_of(const deck::Deck& deck);

// Checks --look and --at-speed before any point is solved: the Segment 4 case and its RMS, each
// look coordinate against the system's u-coordinates, the SHAKE request with its wheelset cards
// at speed v, and that every time lag (PHAS1) comes from a wheelset card, so that it follows the
// speed. Throws InputError.
void check_study_response(const deck::Deck& deck, const std::vector<int>& look, double v);

// The RMS of study_rms_of for each of `look` (1-based system u-coordinates) with every wheelset
// element and every wheelset card after SHAKE at velocity v.
std::vector<double> response_rms(const std::vector<deck::Case>& cases, double v, const std::vector<int>& look);

}  // namespace dynalist::cli
