// Segment 4 results as JSON (coordinates 1-based, frequencies in Hz, phase lag in degrees).
#pragma once
#include <nlohmann/json.hpp>

#include "dynalist/solve/response.hpp"

namespace dynalist::report {

// {"kind": "displacement"|"velocity"|"acceleration", "static_correction": bool,
//  "frequency_response": [{u, freq_hz[], amplitude[], phase_lag_deg[]}],
//  "psd": [{u, freq_hz[], input[], response[], rms, input_rms, median_frequency_hz,
//           input_median_frequency_hz}],
//  "sine": [{u, freq_hz[], input[], response[]}],
//  "periodic": {"input": {...}, "response": [{u, time[], response[], a0_over_2, a[], b[], max, t_max,
//               min, t_min, rms}]}, "warnings": [...]}
nlohmann::json response_json(const solve::ResponseRequest& request, const solve::ResponseResult& result);

}  // namespace dynalist::report
