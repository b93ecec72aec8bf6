// An N-car train deck, written the way a user would punch it.
//
// The C.D.F. gets three components, each defined once: Sample Problem 1's 4-mode flexible car
// (COMGEN, 1.00), its COMGEN truck (2.00) and, for N >= 2, a lateral coupler (3.00: IGEN=0,
// NU=2, NCON=2, NFREE=0, PHI = I, a spring k and damper c between its two coordinates, no mass;
// Segment 1 bypasses the eigen solve for NFREE=0, so a massless component is legal).
// SYN repeats them: PRENAM = 2.,1.,2.,3., 2.,1.,2.,3., ..., 2.,1.,2. (truck, car, truck per
// car, a coupler between neighbours), so car i (1-based) owns system u 25(i-1)+1 .. 25(i-1)+23
// exactly as Sample Problem 1 numbers them, and coupler i follows at 25(i-1)+24, +25.
// G / KDEP: each truck's attachment u1, u2 equals the car's u4, u5 (front) or u6, u7 (rear),
// as in Sample Problem 1; the coupler's u1 equals car i's rear end (car u3, x = -50) and its u2
// car i+1's front end (car u1, x = +50). The truck attachment p and both coupler p are dependent.
// The system eigenvector printout (several lines per mode and u-coordinate, most of a long
// train's listing) is asked for only with `vectors`, and the G matrix by rows (the rest of it: a
// line per row and ten entries) only with `g_matrix`; otherwise the NTYPE=3 START card carries
// INOVEC=1 and IMATX=1 (which suppresses G alone there), which persist to the end of the run.
// SHAKE: one wheelset force card per axle (Sample Problem 1's values), at car_length*(i-1) +
// 0, 8, 83, 91 ft from the first axle, so the lags follow along the train.
// Knows deck text only; the physics is the program's.
#pragma once
#include <string>
#include <string_view>

namespace dynalist::deckgen {

struct TrainDeckOptions {
  int cars = 1;                     // >= 1
  double coupler_stiffness = 1e6;   // lb/ft, lateral, between neighbouring car ends (>= 0)
  double coupler_damping = 1e3;     // lb s/ft (>= 0)
  double car_length = 100.0;        // ft between first axles of neighbouring cars (>= 91, the axle spread)
  int nfreq = 150;                  // SHAKE frequency points (NFREQ)
  double omin = 0.1, omax = 100.0;  // Hz, 0 < omin < omax
  bool periodic = true;             // add SP1's periodic input (NFOUR=25, PERIOD=.2, WAVE/TIME)
  int look_per_car = 3;             // 1..3 of SP1's LOOK per car (car centre u2, rear end u3,
                                    // rear truck frame u20), first cars first
  int max_look = 30;                // cap on NLOOK for long trains (>= 1)
  bool plots = false;               // IPLOT=1,SIZE=10. and NPLOT=1 for every LOOK (as SP1)
  bool vectors = false;             // the system eigenvector printout (as SP1); without it the
                                    // synthesis START card sets INOVEC=1 (tables only)
  bool g_matrix = false;            // the G matrix printout (as SP1); without it IMATX=1 there
};

// The whole deck (title card to the final $START NTYPE=5), fixed-format columns exact, every
// card at most 72 columns with column 1 blank on namelist cards; long PRENAM/KDEP/LAXLE/LOOK/G
// lists continue on further cards, each restarting with a subscripted name.
// Throws std::invalid_argument when an option is out of its range (message names it).
std::string train_deck(const TrainDeckOptions& options);

// System sizes the deck defines (for tests and benchmarks). Same validation as train_deck().
struct TrainSizes {
  int components = 0;   // NCOMP
  int nuncot = 0;       // system u-coordinates
  int nctots = 0;       // system p-coordinates
  int nrowg = 0;        // constraint rows = dependent p-coordinates
  int nindep = 0;       // nctots - nrowg (degrees of freedom)
  int naxle = 0;        // wheelset force cards
};
TrainSizes train_sizes(const TrainDeckOptions& options);

// Sample Problem 1's component cards, verbatim from decks/sample1.dat: the car from its
// $COMPO card to its last u-coordinate card, the same for the truck (newline-terminated).
std::string_view sample1_car_cards();
std::string_view sample1_truck_cards();

}  // namespace dynalist::deckgen
