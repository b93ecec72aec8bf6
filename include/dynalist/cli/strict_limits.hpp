// --strict-limits: the 1976 program limits of Section 2.6 as input errors, for users who must
// reproduce the original program's behaviour exactly.
#pragma once
#include "dynalist/deck/deck.hpp"

namespace dynalist::cli {

// Checks what the deck alone determines (component sizes, NCOMP, NROWG, NAXLE, NLOOK, NPSD,
// NSINE, NFREQ, NFOUR, NTIME, COMGEN nodes). Throws InputError at the offending value.
void check_legacy_limits(const deck::Case& c);
// Limits that need the assembled sizes (C.D.F. components, NCTOTS, NUNCOT, NCOLT, NFREQ x NCOLT).
void check_legacy_cdf_size(int components, const SourceLoc& where);
void check_legacy_system_size(int nctots, int nuncot, int ncolt, const SourceLoc& where);
void check_legacy_response_size(long nfreq, int ncolt, const SourceLoc& where);

}  // namespace dynalist::cli
