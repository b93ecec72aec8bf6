// dynalist study on Sample Problem 1 over conicity and secondary lateral stiffness: every
// critical speed against an independent run, a plain `dynalist sweep` of a deck the test writes
// with the point's values edited into the cards; the results files; resuming; one task of a plan.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "dynalist/core/format.hpp"
#include "support/build_kind.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kBinary = DYNALIST_BINARY;
const std::string kSample1 = std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat";

std::string run(const std::string& args, int& status) {
  std::string output;
  status = dynalist::testing::run_command(kBinary + " " + args, output);
  return output;
}

// Sample Problem 1 with both truck wheelset cards' cone (columns 26-35) and spring 1's stiffness
// (columns 26-40) replaced: the deck a user would write by hand for that point.
std::string edited_sample1(double cone, double stiffness) {
  std::ifstream in(kSample1);
  std::string line, out;
  char field[32];
  while (std::getline(in, line)) {
    if (line.rfind("    5       5.01.33333333", 0) == 0 || line.rfind("    6       5.01.33333333", 0) == 0) {
      std::snprintf(field, sizeof field, "%10.6f", cone);
      line.replace(25, 10, field);
    } else if (line.rfind("    1    1    2    0    2", 0) == 0) {
      std::snprintf(field, sizeof field, "%15.3f", stiffness);
      line.replace(25, 15, field);
    }
    out += line + "\n";
  }
  return out;
}

// Sample Problem 1 with spring 1's stiffness and the velocity (columns 46-55) of every wheelset
// card, the truck's COMGEN cards and the four after SHAKE, replaced; `random` swaps the periodic
// input of its Segment 4 case for the random (PSD) input of Sample Problem 3.
std::string sample1_at(double stiffness, double velocity, bool random) {
  std::ifstream in(kSample1);
  std::string line, out;
  char field[32];
  while (std::getline(in, line)) {
    if (line.find("5.01.33333333") != std::string::npos) {
      std::snprintf(field, sizeof field, "%10.3f", velocity);
      line.replace(45, 10, field);
    } else if (line.rfind("    1    1    2    0    2", 0) == 0) {
      std::snprintf(field, sizeof field, "%15.3f", stiffness);
      line.replace(25, 15, field);
    } else if (random && line.find("NFOUR=25") != std::string::npos) {
      std::getline(in, line);  // NTIME=3,WAVE(1)=...,$END: the end of the periodic input
      line = " NPLOT(1)=1,1,1,OMIN=.1,OMAX=100.,NFREQ=150,\n NPSD=2,AMP(1)=9E-3,9E-9,CYCLS(1)=.1,100.,FLIM=10.,$END";
    }
    out += line + "\n";
  }
  return out;
}

const char* kGrid =
    "--from 100 --to 3000 --vary 'case 2 wheelset * cone=0.02:0.05:4' --vary 'case 2 spring 1 stiffness=1e4:3e4:3'";

TEST(StudyCommand, Sample1CriticalSpeedsMatchASweepOfTheEditedDeck) {
  dynalist::testing::TempFolder tmp("study");
  const std::string dir = (tmp / "s1").string();
  int status = -1;
  const std::string out = run("study " + std::string(kGrid) + " --quiet --out " + dir + " " + kSample1, status);
  ASSERT_EQ(status, 0) << out;
  const std::string csv = dynalist::testing::read_file(dir + "/results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "case 2 wheelset * cone,case 2 spring 1 stiffness,critical_speed,kind,mode,frequency_hz,damping_ratio");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  const nlohmann::json j = nlohmann::json::parse(dynalist::testing::read_file(dir + "/results.json"));
  ASSERT_EQ(j["points"].size(), 12u);
  EXPECT_EQ(j["plots"], (nlohmann::json{"study_critical_speed.png", "study_critical_speed_map.png"}));
  EXPECT_TRUE(fs::file_size(dir + "/study_critical_speed_map.png") > 10000);

  const double cones[] = {0.02, 0.03, 0.04, 0.05}, stiffness[] = {1e4, 2e4, 3e4};
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const nlohmann::json& p = j["points"][3 * i + k];
      EXPECT_NEAR(p["values"][0].get<double>(), cones[i], 1e-15);
      EXPECT_EQ(p["values"][1].get<double>(), stiffness[k]);
      ASSERT_EQ(p["kind"], "critical");
      EXPECT_FALSE(p["sensitivities"].empty());
      // The sanitized build checks the grid's two corners against their own sweeps; the plain
      // build checks every point.
      if (dynalist::testing::kSanitizedBuild && !((i == 0 && k == 0) || (i == 3 && k == 2))) continue;
      const std::string deck = (tmp / ("point" + std::to_string(3 * i + k) + ".dat")).string();
      std::ofstream(deck) << edited_sample1(cones[i], stiffness[k]);
      const std::string json = deck + ".json";
      const std::string sweep = run("sweep --from 100 --to 3000 --threads 1 --no-sensitivities --json " + json + " " + deck, status);
      ASSERT_EQ(status, 0) << sweep;
      const nlohmann::json s = nlohmann::json::parse(dynalist::testing::read_file(json));
      const double expected = s["critical"]["velocity"].get<double>(), got = p["critical_speed"].get<double>();
      EXPECT_NEAR(got, expected, 1e-5 * expected) << "cone " << cones[i] << ", stiffness " << stiffness[k];
      EXPECT_NEAR(p["frequency_hz"].get<double>(), s["critical"]["frequency_hz"].get<double>(),
                  1e-5 * s["critical"]["frequency_hz"].get<double>());
    }
  // The critical speed falls from about 690 at conicity 0.02 as the wheels wear.
  EXPECT_GT(j["points"][0]["critical_speed"].get<double>(), 650);
  EXPECT_LT(j["points"][6]["critical_speed"].get<double>(), 550);
}

TEST(StudyCommand, ARerunSkipsVerifiedPointsAndRedoesABrokenOne) {
  dynalist::testing::TempFolder tmp("study");
  const std::string dir = (tmp / "r").string();
  const std::string args = "study --from 100 --to 3000 --steps 12 --no-sensitivities --quiet --vary "
                           "'case 2 wheelset * cone=0.02:0.05:3' --out " + dir + " " + kSample1;
  int status = -1;
  std::string out = run(args, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find(" 3 POINTS SOLVED, 0 FROM EARLIER RUNS"), std::string::npos) << out;
  const std::string csv = dynalist::testing::read_file(dir + "/results.csv");
  const auto kept = fs::last_write_time(dir + "/points/000000.json");
  std::ofstream(dir + "/points/000001.json") << "{\"truncated\": ";
  out = run(args, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find(" 1 POINTS SOLVED, 2 FROM EARLIER RUNS"), std::string::npos) << out;
  EXPECT_EQ(fs::last_write_time(dir + "/points/000000.json"), kept);
  EXPECT_EQ(dynalist::testing::read_file(dir + "/results.csv"), csv);
  // Another plan in the same folder does not reuse these points.
  out = run("study --from 100 --to 2900 --steps 12 --no-sensitivities --quiet --vary 'case 2 wheelset * cone=0.02:0.05:3' --out " + dir + " " + kSample1, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_NE(out.find(" 3 POINTS SOLVED, 0 FROM EARLIER RUNS"), std::string::npos) << out;
}

TEST(StudyCommand, ATaskSolvesItsChunkAndAssemblyNeedsEveryPoint) {
  dynalist::testing::TempFolder tmp("study");
  const std::string dir = (tmp / "t").string();
  int status = -1;
  std::string out = run("study --from 100 --to 3000 --steps 12 --no-sensitivities --quiet --vary "
                        "'case 2 wheelset * cone=0.02:0.05:3' --out " + dir + " " + kSample1, status);
  ASSERT_EQ(status, 0) << out;
  const std::string csv = dynalist::testing::read_file(dir + "/results.csv");
  fs::remove_all(dir + "/points");
  fs::remove(dir + "/results.csv");
  out = run("study --task 1 " + dir, status);  // the local plan has one point per task
  ASSERT_EQ(status, 0) << out;
  EXPECT_TRUE(fs::exists(dir + "/points/000001.json"));
  EXPECT_FALSE(fs::exists(dir + "/points/000000.json"));
  out = run("study --assemble " + dir, status);
  EXPECT_EQ(status, 2) << out;
  EXPECT_NE(out.find("000000.json: error: point 0 of the study is missing or not of this plan"), std::string::npos) << out;
  for (const char* t : {"0", "2"}) run(std::string("study --task ") + t + " " + dir, status);
  out = run("study --assemble " + dir, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(dynalist::testing::read_file(dir + "/results.csv"), csv);
  out = run("study --task 3 " + dir, status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("--task: error: the plan has 3 tasks (0 to 2)"), std::string::npos) << out;
}

// A Latin-1 title: the plan, the points and the results are JSON, so the title is kept there
// with U+FFFD (docs/json.md); a task run from the plan verifies against the same fingerprint.
TEST(StudyCommand, ALatinOneTitleIsWrittenWithAReplacementCharacter) {
  dynalist::testing::TempFolder tmp("study_latin1");
  std::string deck = dynalist::testing::read_file(kSample1);
  deck.replace(0, deck.find('\n'), " CAF\xC9 TITLE");
  std::ofstream((tmp / "latin1.dat").string(), std::ios::binary) << deck;
  const std::string dir = (tmp / "t").string();
  int status = -1;
  std::string out = run("study --from 100 --to 3000 --steps 12 --no-sensitivities --quiet --vary "
                        "'case 2 wheelset * cone=0.02:0.05:2' --out " + dir + " " + (tmp / "latin1.dat").string(), status);
  ASSERT_EQ(status, 0) << out;
  const auto results = nlohmann::json::parse(dynalist::testing::read_file(dir + "/results.json"));
  EXPECT_EQ(results.at("title").get<std::string>(), "CAF\xEF\xBF\xBD TITLE");
  const std::string csv = dynalist::testing::read_file(dir + "/results.csv");
  fs::remove_all(dir + "/points");
  for (const char* t : {"0", "1"}) {
    out = run(std::string("study --task ") + t + " " + dir, status);
    ASSERT_EQ(status, 0) << out;
  }
  out = run("study --assemble " + dir, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(dynalist::testing::read_file(dir + "/results.csv"), csv);
}

// The response RMS of a point goes through the same last guard as Segment 4 (solve::check_finite):
// a periodic input whose RMS overflows is a numerical error naming the case and speed, not a
// NaN in the results.
TEST(StudyCommand, ANonFiniteResponseRmsIsANumericalError) {
  dynalist::testing::TempFolder tmp("study_nonfinite");
  std::string deck = dynalist::testing::read_file(kSample1);
  const std::string wave = "WAVE(1)=0.,.02,0.,";
  ASSERT_NE(deck.find(wave), std::string::npos);
  deck.replace(deck.find(wave), wave.size(), "WAVE(1)=0.,2E307,0.,");
  std::ofstream((tmp / "huge.dat").string()) << deck;
  int status = -1;
  const std::string out = run("study --from 100 --to 3000 --steps 12 --no-sensitivities --quiet --vary "
                              "'case 2 wheelset * cone=0.02:0.05:2' --look 10 --at-speed 300 --out " +
                                  (tmp / "s").string() + " " + (tmp / "huge.dat").string(),
                              status);
  EXPECT_EQ(status, 3) << out;
  EXPECT_NE(out.find("case 4 at velocity 300: error: the periodic input waveform is not finite"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(tmp / "s" / "results.csv"));
}

TEST(StudyCommand, UnknownNamesAndOptionsAreInputErrors) {
  int status = -1;
  std::string out = run("study --vary 'case 2 wheelset 9 cone=0.02:0.05:4' --out /nonexistent/x " + kSample1, status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("error: the deck has no parameter 'case 2 wheelset 9 cone'; its parameters are:\n"), std::string::npos) << out;
  EXPECT_NE(out.find("\n  case 2 wheelset 2 cone\n"), std::string::npos) << out;
  out = run("study --vary 'a=1:2:2' --out x /nonexistent/deck.dat", status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("/nonexistent/deck.dat: error: cannot read the deck"), std::string::npos) << out;
  out = run("study --list-parameters " + kSample1, status);
  EXPECT_EQ(status, 0);
  EXPECT_NE(out.find("case 2 wheelset 1 cone = 0.025\n"), std::string::npos) << out;
  EXPECT_NE(out.find("case 2 spring 1 stiffness = 17500\n"), std::string::npos) << out;
  out = run("study --out x " + kSample1, status);
  EXPECT_EQ(status, 1);
  EXPECT_NE(out.find("dynalist study: error: give at least one --vary 'NAME=LO:HI:N'"), std::string::npos) << out;
  out = run("study --wait --vary 'a=1:2:2' --out x " + kSample1, status);
  EXPECT_NE(out.find("dynalist study: error: --wait, --chunk and --sbatch-args go with --slurm"), std::string::npos) << out;
}

// --system-method sparse on a 2-car train: the point's critical speed is the dense study's (the
// bisection tolerance apart), the plan names the method, and a task run from the plan alone gives
// the same results (it sweeps the sparse system too: its mode numbers are of the 10 tracked).
TEST(StudyCommand, ASparseStudyMatchesTheDenseOneAndItsPlanKeepsTheMethod) {
  dynalist::testing::TempFolder tmp("study");
  const std::string deck = (tmp / "train2.dat").string();
  int status = -1;
  std::string out = run("train-deck --cars 2 --coupler-stiffness 1e5 -o " + deck, status);
  ASSERT_EQ(status, 0) << out;
  // One point and a coarse tolerance keep it cheap: the grid and the sweep are tested above.
  const std::string grid = "study --quiet --from 600 --to 700 --steps 2 --tolerance 1e-4 --no-sensitivities --vary "
                           "'case 2 wheelset * cone=0.02:0.02:1' ";
  const std::string dense = (tmp / "dense").string(), sparse = (tmp / "sparse").string();
  out = run(grid + "--out " + dense + " " + deck, status);
  ASSERT_EQ(status, 0) << out;
  out = run(grid + "--system-method sparse --least-damped 10 --out " + sparse + " " + deck, status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json d = nlohmann::json::parse(dynalist::testing::read_file(dense + "/results.json"));
  const nlohmann::json s = nlohmann::json::parse(dynalist::testing::read_file(sparse + "/results.json"));
  EXPECT_EQ(d["system_method"], "dense");
  EXPECT_FALSE(d.contains("least_damped"));
  EXPECT_EQ(s["system_method"], "sparse");
  EXPECT_EQ(s["least_damped"], 10);
  ASSERT_EQ(s["points"].size(), 1u);
  ASSERT_EQ(s["points"][0]["kind"], "critical");
  const double expected = d["points"][0]["critical_speed"].get<double>();
  EXPECT_NEAR(s["points"][0]["critical_speed"].get<double>(), expected, 2e-4 * expected);
  EXPECT_NEAR(expected, 690.84, 0.1);
  EXPECT_LE(s["points"][0]["mode"].get<int>(), 10);
  const nlohmann::json plan = nlohmann::json::parse(dynalist::testing::read_file(sparse + "/plan.json"));
  EXPECT_EQ(plan["system_method"], "sparse");
  EXPECT_EQ(plan["least_damped"], 10);
  EXPECT_FALSE(nlohmann::json::parse(dynalist::testing::read_file(dense + "/plan.json")).contains("system_method"));

  const std::string csv = dynalist::testing::read_file(sparse + "/results.csv");
  fs::remove_all(sparse + "/points");
  out = run("study --quiet --task 0 " + sparse, status);
  ASSERT_EQ(status, 0) << out;
  out = run("study --assemble " + sparse, status);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(dynalist::testing::read_file(sparse + "/results.csv"), csv);

  // Usage errors (exit 1) before anything is read or solved.
  for (const auto& [args, message] : {std::pair<std::string, std::string>{"--least-damped 4", "applies to --system-method sparse only"},
                                      {"--system-method sparse --least-damped 0", "must be at least 1 in a study"}}) {
    out = run("study " + args + " --vary 'a=1:2:2' --out x " + deck, status);
    EXPECT_EQ(status, 1) << args;
    EXPECT_NE(out.find("dynalist study: error: --least-damped " + message), std::string::npos) << out;
  }
}

// `text` with its one occurrence of `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) throw std::logic_error("not once: " + from);
  return text.replace(at, from.size(), to);
}

// The response RMS by LOOK coordinate that a plain run of `deck` writes in its JSON (Segment 4).
std::map<int, double> segment4_rms(const std::string& deck, bool random) {
  int status = -1;
  const std::string folder = deck + ".tapes";
  fs::create_directories(folder);
  const std::string out = run("--no-plots --tapes " + folder + " --json " + deck + ".json -o " + deck + ".lst " + deck, status);
  EXPECT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(dynalist::testing::read_file(deck + ".json"));
  std::map<int, double> rms;
  for (const auto& c : j["cases"])
    if (c["ntype"] == 4)
      for (const auto& r : random ? c["psd"] : c["periodic"]["response"]) rms[r["u"].get<int>()] = r["rms"].get<double>();
  return rms;
}

std::vector<std::string> csv_cells(const std::string& row) {
  std::vector<std::string> cells(1);
  for (char c : row) {
    if (c == ',') cells.emplace_back();
    else cells.back() += c;
  }
  return cells;
}

// --look 20 --look 10,11 --at-speed 300 on Sample Problem 1 over the secondary lateral stiffness,
// with its periodic input and with random input: each point's RMS is the one a plain run of the
// deck with that stiffness and 300 punched into every wheelset card writes, the CSV columns
// follow the --look order, and a rerun with another speed solves every point again (the plan's
// fingerprint for the other options is StudyPlan.TheFingerprintFollowsLookAndSpeed).
TEST(StudyCommand, ResponseRmsMatchesSegment4OfTheDeckEditedToThePointAndSpeed) {
  for (const bool random : {false, true}) {
    SCOPED_TRACE(random ? "random input (NPSD)" : "periodic input (NFOUR)");
    dynalist::testing::TempFolder tmp("study-rms");
    const std::string deck = (tmp / "sp1.dat").string(), dir = (tmp / "s").string();
    std::ofstream(deck) << sample1_at(17500, 450, random);
    const std::string args = "study --from 400 --to 800 --steps 4 --no-sensitivities --quiet "
                             "--vary 'case 2 spring 1 stiffness=1e4:3e4:2' "
                             "--look 20 --look 10,11 --at-speed 300 --out " + dir + " " + deck;
    int status = -1;
    std::string out = run(args, status);
    ASSERT_EQ(status, 0) << out;
    const std::string csv = dynalist::testing::read_file(dir + "/results.csv");
    std::istringstream rows(csv);
    std::string header, row;
    std::getline(rows, header);
    EXPECT_EQ(header, "case 2 spring 1 stiffness,critical_speed,kind,mode,frequency_hz,damping_ratio,rms_u20,rms_u10,rms_u11");
    const nlohmann::json j = nlohmann::json::parse(dynalist::testing::read_file(dir + "/results.json"));
    EXPECT_EQ(j["response"]["look"], (nlohmann::json{20, 10, 11}));
    EXPECT_EQ(j["response"]["at_speed"], 300.0);
    EXPECT_EQ(j["response"]["rms_of"], random ? "psd" : "periodic");
    EXPECT_EQ(j["response"]["columns"], (nlohmann::json{"rms_u20", "rms_u10", "rms_u11"}));
    ASSERT_EQ(j["points"].size(), 2u);
    const double stiffness[] = {1e4, 3e4};
    for (std::size_t k = 0; k < 2; ++k) {
      SCOPED_TRACE("stiffness " + std::to_string(stiffness[k]));
      const nlohmann::json& p = j["points"][k];
      const std::string point_deck = (tmp / ("point" + std::to_string(k) + ".dat")).string();
      std::ofstream(point_deck) << sample1_at(stiffness[k], 300, random);
      const std::map<int, double> plain = segment4_rms(point_deck, random);
      ASSERT_EQ(plain.size(), 3u);
      ASSERT_TRUE(std::getline(rows, row));
      const std::vector<std::string> cells = csv_cells(row);
      ASSERT_EQ(cells.size(), 9u) << row;
      const int look[] = {20, 10, 11};
      for (std::size_t c = 0; c < 3; ++c) {
        const std::string column = "rms_u" + std::to_string(look[c]);
        const double got = p[column].get<double>(), expected = plain.at(look[c]);
        EXPECT_NEAR(got, expected, 1e-12 * expected) << column;
        EXPECT_EQ(cells[6 + c], dynalist::format_double("%.9g", got)) << column;
      }
      // The speed reaches the response: at the deck's own 450 the RMS differs.
      if (k == 0 && !random) {
        const std::string own = (tmp / "own.dat").string();
        std::ofstream(own) << sample1_at(stiffness[k], 450, random);
        const std::map<int, double> at450 = segment4_rms(own, random);
        EXPECT_GT(std::abs(at450.at(10) / plain.at(10) - 1), 1e-3);
      }
    }
    EXPECT_FALSE(std::getline(rows, row));
    if (random) continue;
    out = run(args, status);
    EXPECT_NE(out.find(" 0 POINTS SOLVED, 2 FROM EARLIER RUNS"), std::string::npos) << out;
    out = run(replaced(args, "--at-speed 300", "--at-speed 310"), status);
    ASSERT_EQ(status, 0) << out;
    EXPECT_NE(out.find(" 2 POINTS SOLVED, 0 FROM EARLIER RUNS"), std::string::npos) << out;
  }
}

// `case * wheelset * cone` sets the truck's wheelset cards and the force cards after SHAKE (whose
// cone makes the force): the RMS is that of a plain run of the deck with all six cones edited.
TEST(StudyCommand, AConicityStudyMovesTheForceCardsToo) {
  dynalist::testing::TempFolder tmp("study-cone");
  const std::string dir = (tmp / "s").string();
  int status = -1;
  const std::string out = run("study --from 400 --to 800 --steps 4 --no-sensitivities --quiet --vary "
                              "'case * wheelset * cone=0.02:0.04:2' --look 11 --at-speed 450 --out " + dir + " " + kSample1,
                              status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(dynalist::testing::read_file(dir + "/results.json"));
  ASSERT_EQ(j["points"].size(), 2u);
  const double cones[] = {0.02, 0.04};
  for (std::size_t k = 0; k < 2; ++k) {
    std::ifstream in(kSample1);
    std::string line, text;
    char field[32];
    std::snprintf(field, sizeof field, "%10.6f", cones[k]);
    while (std::getline(in, line)) text += (line.find("5.01.33333333") != std::string::npos ? line.replace(25, 10, field) : line) + "\n";
    const std::string deck = (tmp / ("cone" + std::to_string(k) + ".dat")).string();
    std::ofstream(deck) << text;
    const double expected = segment4_rms(deck, false).at(11), got = j["points"][k]["rms_u11"].get<double>();
    EXPECT_NEAR(got, expected, 1e-12 * expected) << "cone " << cones[k];
  }
}

// Every --look mistake is an input error (exit 1) found before the study folder is made.
TEST(StudyCommand, LookErrorsAreInputErrorsCheckedBeforeAnyWork) {
  dynalist::testing::TempFolder tmp("study-look");
  const std::string sp1 = dynalist::testing::read_file(kSample1);
  const std::string periodic = "NFOUR=25,PERIOD=.2,\n NTIME=3,WAVE(1)=0.,.02,0.,TIME(1)=0.,.1,.2,$END";
  std::string no_segment4 = sp1;
  const auto segment4 = no_segment4.find(" $START NTYPE=4"), segment5 = no_segment4.find(" $START NTYPE=5");
  no_segment4.erase(segment4, segment5 - segment4);
  const std::map<std::string, std::string> decks = {
      {"no4.dat", no_segment4},
      {"no_rms.dat", replaced(sp1, periodic, "$END")},
      {"phas1.dat", replaced(replaced(replaced(sp1, "NWHEEL=4,", "NWHEEL=3,"), "LOOK(1)=10,11,20,\n", "LOOK(1)=10,11,20,\n PHAS1(4)=.2,\n"),
                             "   23       5.01.33333333      .025   3.0E+06   4.5E+02       91.\n", "")}};
  for (const auto& [name, text] : decks) std::ofstream(tmp / name) << text;
  const std::string grid = "study --vary 'case 2 spring 1 stiffness=1e4:3e4:2' --out " + (tmp / "s").string() + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--look 10 --at-speed 300 " + (tmp / "no4.dat").string(),
       "no4.dat: error: --look needs a Segment 4 (NTYPE=4) case after the deck's last Segment 3 case; the deck has none"},
      {"--look 10 --at-speed 300 " + (tmp / "no_rms.dat").string(),
       "no_rms.dat:99:2: error: --look: this Segment 4 case computes no response RMS; it needs NPSD (random response) or NFOUR (periodic response)"},
      {"--look 10 --at-speed 300 " + (tmp / "phas1.dat").string(),
       "phas1.dat:100:11: error: --at-speed: PHAS1(4) is a time lag at the deck's own speed; give it on a wheelset card after SHAKE (velocity and distance, the other fields blank) so that it follows the speed"},
      {"--look 10,24 --at-speed 300 " + kSample1, "--look: error: u24 is not a system u-coordinate: the system has u1 to u23"},
      {"--look 10,x --at-speed 300 " + kSample1,
       "--look: error: 'x' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)"},
      {"--look 10 --look 11,10 --at-speed 300 " + kSample1, "--look: error: u10 is given twice"},
      {"--look 10 " + kSample1, "dynalist study: error: --look and --at-speed go together"},
      {"--at-speed 300 " + kSample1, "dynalist study: error: --look and --at-speed go together"},
      {"--look 10 --at-speed 0 " + kSample1, "dynalist study: error: --at-speed needs a speed greater than 0, not '0'"},
  };
  for (const auto& [args, message] : cases) {
    int status = -1;
    const std::string out = run(grid + args, status);
    EXPECT_EQ(status, 1) << args << "\n" << out;
    EXPECT_NE(out.find(message), std::string::npos) << args << "\n" << out;
    EXPECT_FALSE(fs::exists(tmp / "s")) << args;
  }
}

}  // namespace
