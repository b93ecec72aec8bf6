// The memory a case's dense matrices need, estimated from the sizes the deck asks for before
// any of them is allocated, and refused at the card when it exceeds the memory available
// (core::available_memory, or --max-memory). What is counted:
//   Segment 1: AMASS, DAMP, STIFF (n x n, n = NCON+NFREE) and PHI (NU x n) in doubles, and the
//     component eigenproblem of the 2 NFREE free states with what follows it (complex matrices
//     of that order: the eigenvectors, their left vectors, working copies, the tape and JSON);
//   Segment 3 (dense system method): the synthesised state's E and F and the system
//     eigenproblem with the modal blocks, the M.D.F. and the JSON (complex matrices of the state's
//     order s: the components' constrained states 2 NCON and kept modes, less 2 NROWG).
// The numbers of matrices are those of the measured peak memory (docs/performance.md, "Memory of
// a case"); vectors, the listing and the program itself are left out.
#pragma once
#include <string>
#include <vector>

#include "dynalist/core/location.hpp"
#include "dynalist/core/memory.hpp"
#include "dynalist/deck/group_values.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/solve/component_modes.hpp"

namespace dynalist::cli {

struct MemoryEstimate {
  double bytes = 0;
  SourceLoc loc;      // the card that asked for it
  std::string sizes;  // what decided it: "NU = 4, NCON+NFREE = 50000, NFREE = 50000"
};

// Segment 1: from COMPO's NU, NCON and NFREE (at NFREE's card, else COMPO's).
MemoryEstimate segment1_memory(const deck::GroupValues& compo);

// Segment 3, dense method: from the components SYN assembles (at SYN's card).
MemoryEstimate segment3_memory(const deck::GroupValues& syn, const request::SynRequest& request,
                               const std::vector<solve::ComponentData>& cdf);

// The limit a run holds its cases to: --max-memory's bytes when given (max_memory > 0), else
// core::available_memory().
core::MemoryLimit memory_limit(double max_memory);

// Throws InputError at estimate.loc when the estimate exceeds limit.bytes: "the case needs
// about 2.38 TiB for its dense matrices (NU = 1, NCON+NFREE = 50000, NFREE = 50000), more than
// the 7.75 GiB of memory available (physical memory; --max-memory SIZE sets the limit)".
void check_memory(const MemoryEstimate& estimate, const core::MemoryLimit& limit);

}  // namespace dynalist::cli
