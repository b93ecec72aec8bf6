// dynalist study on Sample Problem 1 over conicity and secondary lateral stiffness: every
// critical speed against an independent run, a plain `dynalist sweep` of a deck the test writes
// with the point's values edited into the cards; the results files; resuming; one task of a plan.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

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

}  // namespace
