// `dynalist --csv DIR`: the files and headers for Sample Problem 1 (system modes, frequency and
// periodic responses) and Sample Problem 3 (component modes, a truncated system, PSDs), every
// number the JSON's; the folder checked before any case runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "run_support.hpp"

namespace fs = std::filesystem;

namespace dynalist::testing {
namespace {

using json = nlohmann::json;
using Table = std::vector<std::vector<std::string>>;  // rows of fields, the header first

Table read_csv(const fs::path& file) {
  Table t;
  std::istringstream in(read_file(file.string()));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::size_t from = 0;
    for (std::size_t comma; (comma = line.find(',', from)) != std::string::npos; from = comma + 1)
      fields.push_back(line.substr(from, comma - from));
    fields.push_back(line.substr(from));
    t.push_back(std::move(fields));
  }
  return t;
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

const json& case_of(const json& run, int number) {
  for (const json& c : run.at("cases"))
    if (c.at("case") == number) return c;
  throw std::runtime_error("no case " + std::to_string(number));
}

// The field is the JSON's number as the JSON writes it, and reads back as the same double.
void expect_same(const std::string& field, const json& value, const std::string& where) {
  EXPECT_EQ(field, value.dump()) << where;
  if (value.is_number_float()) {
    EXPECT_EQ(std::stod(field), value.get<double>()) << where;
  }
}

// A curve file: one column per JSON array of the curve object, one row per index.
void expect_curve(const fs::path& file, const json& curve, const std::vector<std::string>& keys) {
  const Table t = read_csv(file);
  ASSERT_FALSE(t.empty()) << file;
  EXPECT_EQ(t[0], keys) << file;
  ASSERT_EQ(t.size(), 1 + curve.at(keys[0]).size()) << file;
  for (std::size_t i = 1; i < t.size(); ++i) {
    ASSERT_EQ(t[i].size(), keys.size()) << file << " row " << i;
    for (std::size_t k = 0; k < keys.size(); ++k)
      expect_same(t[i][k], curve.at(keys[k]).at(i - 1), file.filename().string() + " row " + std::to_string(i) + " " + keys[k]);
  }
}

void expect_modes(const fs::path& file, const json& modes, bool component_column, const json& component = nullptr) {
  const Table t = read_csv(file);
  std::vector<std::string> header{"mode", "re", "im", "magnitude", "frequency_hz", "damping_ratio", "principal_u_1",
                                  "principal_u_2", "principal_u_3"};
  if (component_column) header.insert(header.begin(), "component");
  ASSERT_FALSE(t.empty()) << file;
  EXPECT_EQ(t[0], header) << file;
  ASSERT_EQ(t.size(), 1 + modes.size()) << file;
  const std::size_t c = component_column ? 1 : 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const json& m = modes[i - 1];
    const std::string where = file.filename().string() + " row " + std::to_string(i);
    ASSERT_EQ(t[i].size(), header.size()) << where;
    if (component_column) {
      EXPECT_EQ(t[i][0], component.get<std::string>()) << where;
    }
    expect_same(t[i][c + 0], m.at("number"), where);
    expect_same(t[i][c + 1], m.at("eigenvalue").at(0), where);
    expect_same(t[i][c + 2], m.at("eigenvalue").at(1), where);
    expect_same(t[i][c + 3], m.at("magnitude"), where);
    expect_same(t[i][c + 4], m.at("frequency_hz"), where);
    expect_same(t[i][c + 5], m.at("damping_ratio"), where);
    for (std::size_t k = 0; k < 3; ++k) expect_same(t[i][c + 6 + k], m.at("principal_u").at(k), where);
  }
}

TEST(CsvOutput, SampleProblem1TablesAreTheJsonNumbers) {
  TempFolder dir("csv_sp1");
  const fs::path csv = dir / "tables";  // created by the run
  const DeckRun r = run_deck("decks/sample1.dat", dir.path(), dir.path(), "--no-plots --quiet --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files_in(csv), (std::set<std::string>{"case03_system_modes.csv", "case04_periodic_extremes.csv",
                                                  "case04_periodic_input.csv", "case04_u010_freq.csv",
                                                  "case04_u010_periodic.csv", "case04_u011_freq.csv",
                                                  "case04_u011_periodic.csv", "case04_u020_freq.csv",
                                                  "case04_u020_periodic.csv"}));
  expect_modes(csv / "case03_system_modes.csv", case_of(r.json, 3).at("modes"), false);
  const json& seg4 = case_of(r.json, 4);
  for (const json& f : seg4.at("frequency_response")) {
    char name[64];
    std::snprintf(name, sizeof name, "case04_u%03d_freq.csv", f.at("u").get<int>());
    expect_curve(csv / name, f, {"freq_hz", "amplitude", "phase_lag_deg"});
  }
  const json& periodic = seg4.at("periodic");
  expect_curve(csv / "case04_periodic_input.csv", periodic.at("input"), {"time", "input"});
  const Table extremes = read_csv(csv / "case04_periodic_extremes.csv");
  ASSERT_EQ(extremes.size(), 2 + periodic.at("response").size());
  EXPECT_EQ(extremes[0], (std::vector<std::string>{"signal", "max", "t_max", "min", "t_min", "rms"}));
  for (std::size_t i = 1; i < extremes.size(); ++i) {
    const json& curve = i == 1 ? periodic.at("input") : periodic.at("response").at(i - 2);
    EXPECT_EQ(extremes[i][0], i == 1 ? std::string("input") : "u" + std::to_string(curve.at("u").get<int>()));
    const std::vector<std::string> keys{"max", "t_max", "min", "t_min", "rms"};
    for (std::size_t k = 0; k < keys.size(); ++k) expect_same(extremes[i][k + 1], curve.at(keys[k]), "extremes " + keys[k]);
    if (i > 1) {
      char name[64];
      std::snprintf(name, sizeof name, "case04_u%03d_periodic.csv", curve.at("u").get<int>());
      expect_curve(csv / name, curve, {"time", "response"});
    }
  }
}

TEST(CsvOutput, SampleProblem3ComponentModesAndPsdStatistics) {
  TempFolder dir("csv_sp3");
  for (const char* deck : {"decks/sample1.dat", "decks/sample2.dat"})
    ASSERT_EQ(run_deck(deck, dir.path(), dir.path()).status, 0) << deck;
  const fs::path csv = dir / "sp3";
  const DeckRun r = run_deck("decks/sample3.dat", dir.path(), dir.path(), "--no-plots --quiet --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(files_in(csv), (std::set<std::string>{"case02_component_modes.csv", "case04_system_modes.csv",
                                                  "case05_psd_statistics.csv", "case05_u010_freq.csv",
                                                  "case05_u010_psd.csv", "case05_u011_freq.csv", "case05_u011_psd.csv",
                                                  "case05_u020_freq.csv", "case05_u020_psd.csv"}));
  const json& component = case_of(r.json, 2);
  expect_modes(csv / "case02_component_modes.csv", component.at("modes"), true, component.at("component"));
  expect_modes(csv / "case04_system_modes.csv", case_of(r.json, 4).at("modes"), false);
  const json& psd = case_of(r.json, 5).at("psd");
  const Table stats = read_csv(csv / "case05_psd_statistics.csv");
  const std::vector<std::string> keys{"u", "rms", "median_frequency_hz", "input_rms", "input_median_frequency_hz"};
  ASSERT_EQ(stats.size(), 1 + psd.size());
  EXPECT_EQ(stats[0], keys);
  for (std::size_t i = 1; i < stats.size(); ++i) {
    for (std::size_t k = 0; k < keys.size(); ++k) expect_same(stats[i][k], psd.at(i - 1).at(keys[k]), "psd statistics " + keys[k]);
    char name[64];
    std::snprintf(name, sizeof name, "case05_u%03d_psd.csv", psd.at(i - 1).at("u").get<int>());
    expect_curve(csv / name, psd.at(i - 1), {"freq_hz", "input", "response"});
  }
}

TEST(CsvOutput, TheFolderIsCheckedBeforeAnyCaseRuns) {
  TempFolder dir("csv_bad");
  { std::ofstream(dir / "file") << "x"; }
  DeckRun r = run_deck("decks/sample1.dat", dir.path(), dir.path(), "--no-plots --quiet --csv " + (dir / "file").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "file").string() + ": error: cannot create the CSV folder: Not a directory"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "TAPE12")) << "no case ran";
  // A run refused before it starts writes no tables, so the refusal is the only message.
  const std::string under_file = (dir / "file" / "sub").string();
  r = run_deck("decks/sample1.dat", dir.path(), dir.path(), "--no-plots --quiet --csv " + under_file);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, under_file + ": error: cannot create the CSV folder: Not a directory\n");
  r = run_deck("decks/sample1.dat", dir.path(), dir.path(), "--no-plots --csv -");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("dynalist: error: --csv - : the CSV tables are one file per table and need a folder (--csv DIR)"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace dynalist::testing
