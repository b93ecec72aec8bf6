// CSV tables from JSON cases: names, headers, the JSON's number text, quoting, empty fields for
// non-finite numbers, repeated coordinates and the sparse system's residual column.
#include "dynalist/report/csv_tables.hpp"

#include <gtest/gtest.h>

namespace dynalist::report {
namespace {

using json = nlohmann::json;

TEST(CsvTables, FieldsAreTheJsonTextQuotedWhenNeeded) {
  EXPECT_EQ(csv_field(json(0.1)), "0.1");
  EXPECT_EQ(csv_field(json(1e-300)), json(1e-300).dump());
  EXPECT_EQ(csv_field(json(0.0)), "0.0");
  EXPECT_EQ(csv_field(json(12)), "12");
  EXPECT_EQ(csv_field(json(nullptr)), "");
  EXPECT_EQ(csv_field(json("2.00")), "2.00");
  EXPECT_EQ(csv_field(json("a,b")), "\"a,b\"");
  EXPECT_EQ(csv_field(json("say \"hi\"")), "\"say \"\"hi\"\"\"");
}

TEST(CsvTables, ModesOfAComponentAndOfASparseSystem) {
  const json cases = json::parse(R"([
    {"case": 1, "segment": 1, "component": "2.00",
     "modes": [{"number": 1, "eigenvalue": [-0.5, 3.25], "magnitude": 3.3, "frequency_hz": 0.517,
                "damping_ratio": null, "principal_u": [4]},
               {"number": 2, "eigenvalue": [-0.5, -3.25], "magnitude": 3.3, "frequency_hz": 0.517,
                "damping_ratio": 0.15, "principal_u": [4, 2]}]},
    {"case": 2, "segment": 2},
    {"case": 3, "segment": 3, "system_method": "sparse",
     "least_damped": [{"number": 1, "eigenvalue": [-0.01, 20.0], "magnitude": 20.0, "frequency_hz": 3.18,
                       "damping_ratio": 0.0005, "principal_u": [7, 1, 3], "residual": 1e-12}]}])");
  const auto tables = csv_tables(cases);
  ASSERT_EQ(tables.size(), 2u);
  EXPECT_EQ(tables[0].name, "case01_component_modes.csv");
  EXPECT_EQ(tables[0].text,
            "component,mode,re,im,magnitude,frequency_hz,damping_ratio,principal_u_1,principal_u_2\n"
            "2.00,1,-0.5,3.25,3.3,0.517,,4,\n"
            "2.00,2,-0.5,-3.25,3.3,0.517,0.15,4,2\n");
  EXPECT_EQ(tables[1].name, "case03_system_modes.csv");
  EXPECT_EQ(tables[1].text,
            "mode,re,im,magnitude,frequency_hz,damping_ratio,principal_u_1,principal_u_2,principal_u_3,residual\n"
            "1,-0.01,20.0,20.0,3.18,0.0005,7,1,3,1e-12\n");
}

TEST(CsvTables, ResponseCurvesStatisticsAndARepeatedCoordinate) {
  const json cases = json::parse(R"([
    {"case": 4, "segment": 4,
     "frequency_response": [{"u": 10, "freq_hz": [0.1, 0.2], "amplitude": [1.5, 2.5], "phase_lag_deg": [3.0, -4.0]},
                            {"u": 10, "freq_hz": [0.1], "amplitude": [1.5], "phase_lag_deg": [3.0]}],
     "psd": [{"u": 7, "freq_hz": [1.0], "input": [0.25], "response": [0.5], "rms": 0.1,
              "median_frequency_hz": 2.0, "input_rms": 0.3, "input_median_frequency_hz": 1.5}],
     "sine": [{"u": 2, "freq_hz": [4.0, 8.0], "input": [1.0, 1.0], "response": [0.5, null]}],
     "periodic": {"period": 0.2,
                  "input": {"time": [0.0, 0.1], "input": [1.0, 2.0], "max": 2.0, "t_max": 0.1, "min": 1.0, "t_min": 0.0, "rms": 1.5},
                  "response": [{"u": 3, "time": [0.0, 0.1], "response": [5.0, 6.0], "max": 6.0, "t_max": 0.1,
                                "min": 5.0, "t_min": 0.0, "rms": 5.5}]}}])");
  const auto tables = csv_tables(cases);
  std::vector<std::string> names;
  for (const auto& t : tables) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"case04_u010_freq.csv", "case04_u010_freq_2.csv", "case04_u007_psd.csv",
                                             "case04_u002_sine.csv", "case04_psd_statistics.csv", "case04_periodic_input.csv",
                                             "case04_u003_periodic.csv", "case04_periodic_extremes.csv"}));
  EXPECT_EQ(tables[0].text, "freq_hz,amplitude,phase_lag_deg\n0.1,1.5,3.0\n0.2,2.5,-4.0\n");
  EXPECT_EQ(tables[2].text, "freq_hz,input,response\n1.0,0.25,0.5\n");
  EXPECT_EQ(tables[1].text, "freq_hz,amplitude,phase_lag_deg\n0.1,1.5,3.0\n");
  EXPECT_EQ(tables[3].text, "freq_hz,input,response\n4.0,1.0,0.5\n8.0,1.0,\n");
  EXPECT_EQ(tables[4].text, "u,rms,median_frequency_hz,input_rms,input_median_frequency_hz\n7,0.1,2.0,0.3,1.5\n");
  EXPECT_EQ(tables[5].text, "time,input\n0.0,1.0\n0.1,2.0\n");
  EXPECT_EQ(tables[6].text, "time,response\n0.0,5.0\n0.1,6.0\n");
  EXPECT_EQ(tables[7].text, "signal,max,t_max,min,t_min,rms\ninput,2.0,0.1,1.0,0.0,1.5\nu3,6.0,0.1,5.0,0.0,5.5\n");
}

TEST(CsvTables, ACaseWithoutTablesGivesNone) {
  EXPECT_TRUE(csv_tables(json::parse(R"([{"case": 1, "segment": 1, "eigenproblem": "bypassed"}, {"case": 2, "segment": 2}])")).empty());
  EXPECT_TRUE(csv_tables(json::array()).empty());
}

}  // namespace
}  // namespace dynalist::report
