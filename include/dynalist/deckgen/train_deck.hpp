// An N-car train deck, written the way a user would punch it: per car Sample Problem 1's
// 4-mode flexible car (COMGEN, component 1.00) between two COMGEN trucks (component 2.00),
// a lateral coupler component (3.00) joining each car's rear end (x = -50) to the next car's
// front end (x = +50), the SYN constraints G / KDEP tying trucks and couplers to the cars, and
// SHAKE with one wheelset force card per axle, its distance from the first axle giving the lag.
// Knows deck text only; the physics is the program's.
#pragma once
#include <string>

namespace dynalist::deckgen {

struct TrainDeckOptions {
  int cars = 1;                     // >= 1
  double coupler_stiffness = 1e6;   // lb/ft, lateral, between neighbouring car ends
  double coupler_damping = 1e3;     // lb s/ft
  double car_length = 100.0;        // ft between coupler ends (car nodes 2 and 3 at +-50)
  int nfreq = 150;                  // SHAKE frequency points (NFREQ)
  double omin = 0.1, omax = 100.0;  // Hz
  bool periodic = true;             // add SP1's periodic input (NFOUR=25, PERIOD=.2, WAVE/TIME)
  int look_per_car = 3;             // SP1's LOOK (car u1 end, u2 centre, rear truck frame) per car, first cars first
  int max_look = 30;                // cap on NLOOK for long trains
  bool plots = false;               // IPLOT on the Segment 4 case
};

// The whole deck (title card to the final $START NTYPE=5), fixed-format columns exact.
// Throws std::invalid_argument for cars < 1 or a non-positive length / NFREQ.
std::string train_deck(const TrainDeckOptions& options);

// System sizes the deck defines (for tests and benchmarks).
struct TrainSizes {
  int components = 0;   // NCOMP
  int nuncot = 0;       // system u-coordinates
  int nctots = 0;       // system p-coordinates
  int nrowg = 0;        // constraint rows = dependent p-coordinates
  int nindep = 0;       // nctots - nrowg (degrees of freedom)
  int naxle = 0;        // wheelset force cards
};
TrainSizes train_sizes(const TrainDeckOptions& options);

}  // namespace dynalist::deckgen
