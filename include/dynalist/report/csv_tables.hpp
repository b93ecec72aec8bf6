// The tables of a run as CSV files (`dynalist --csv DIR`, docs/csv.md): one file per table a user
// would put in a spreadsheet, each with a header row. Made from the run's JSON cases, so every
// number is the JSON's, written the same way (shortest text that reads back as the same double).
// Format only: the caller writes the files.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dynalist::report {

struct CsvTable {
  std::string name;  // file name in the folder: "case03_system_modes.csv"
  std::string text;  // header row and data rows, '\n'-terminated
};

// For the "cases" array of the JSON results (docs/json.md), in case order:
//   Segment 1 modes:   caseNN_component_modes.csv  component,mode,re,im,magnitude,frequency_hz,
//                      damping_ratio,principal_u_1,... (one column per principal coordinate)
//   Segment 3 modes:   caseNN_system_modes.csv     the same without component (sparse: + residual)
//   Segment 4 curves:  caseNN_uUUU_freq.csv        freq_hz,amplitude,phase_lag_deg
//                      caseNN_uUUU_psd.csv         freq_hz,input,response
//                      caseNN_uUUU_sine.csv        freq_hz,input,response
//                      caseNN_uUUU_periodic.csv    time,response
//                      caseNN_periodic_input.csv   time,input
//   statistics:        caseNN_psd_statistics.csv   u,rms,median_frequency_hz,input_rms,input_median_frequency_hz
//                      caseNN_periodic_extremes.csv signal,max,t_max,min,t_min,rms (signal "input" or "uU")
// A name met twice in one run (a coordinate listed twice in LOOK) gets "_2", "_3" before ".csv".
// A non-finite number (null in the JSON) is an empty field.
std::vector<CsvTable> csv_tables(const nlohmann::json& cases);

// One CSV field: a number as the JSON writes it, a string quoted when it holds a comma, a quote
// or a line break ("" doubles a quote), null empty.
std::string csv_field(const nlohmann::json& value);

}  // namespace dynalist::report
