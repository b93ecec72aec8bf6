// `dynalist train-deck`: its options, and the generated decks through the real executable:
// one car gives Sample Problem 1's system eigenvalues, three cars run clean with the sizes
// train_sizes() states, and with a zero coupler the cars decouple into N copies of SP1.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "dynalist/cli/train_deck_command.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

namespace fs = std::filesystem;
using cplx = std::complex<double>;

using testing::TempFolder;

std::string quote(const fs::path& p) { return "'" + p.string() + "'"; }

struct DeckRun {
  int status = -1;
  std::string output;
  nlohmann::json json;
};

// Runs the deck in a fresh tapes folder with listing and JSON (no plots).
DeckRun run_deck(const fs::path& deck, const TempFolder& dir, const std::string& stem) {
  fs::create_directories(dir / (stem + "_tapes"));
  DeckRun r;
  r.status = testing::run_command(std::string(DYNALIST_BINARY) + " --no-plots --tapes " + quote(dir / (stem + "_tapes")) +
                                      " -o " + quote(dir / (stem + ".lst")) + " --json " + quote(dir / (stem + ".json")) +
                                      " " + quote(deck),
                                  r.output);
  std::ifstream j(dir / (stem + ".json"));
  if (j) r.json = nlohmann::json::parse(j);
  return r;
}

fs::path generate(const TempFolder& dir, const std::string& stem, const std::string& options) {
  const fs::path deck = dir / (stem + ".dat");
  std::string out;
  const int status = testing::run_command(std::string(DYNALIST_BINARY) + " train-deck " + options + " -o " + quote(deck), out);
  EXPECT_EQ(status, 0) << out;
  return deck;
}

const nlohmann::json& case_of(const nlohmann::json& run, int ntype) {
  for (const auto& c : run.at("cases"))
    if (c.at("ntype") == ntype) return c;
  throw std::runtime_error("no case with NTYPE " + std::to_string(ntype));
}

std::vector<cplx> eigenvalues(const nlohmann::json& segment3) {
  std::vector<cplx> out;
  for (const auto& e : segment3.at("eigenvalues")) out.emplace_back(e.at(0).get<double>(), e.at(1).get<double>());
  return out;
}

TEST(TrainDeckOptions, ParsesEveryOption) {
  auto p = parse_train_deck_options({"--cars", "7", "--coupler-stiffness", "2.5e5", "--coupler-damping", "0",
                                     "--car-length", "120", "--nfreq", "40", "--no-periodic", "--plots", "--vectors", "--g-matrix", "-o", "t.dat"});
  ASSERT_EQ(p.error, "");
  EXPECT_EQ(p.options.cars, 7);
  EXPECT_EQ(p.options.coupler_stiffness, 2.5e5);
  EXPECT_EQ(p.options.coupler_damping, 0.0);
  EXPECT_EQ(p.options.car_length, 120.0);
  EXPECT_EQ(p.options.nfreq, 40);
  EXPECT_FALSE(p.options.periodic);
  EXPECT_TRUE(p.options.plots);
  EXPECT_TRUE(p.options.vectors);
  EXPECT_TRUE(p.options.g_matrix);
  EXPECT_FALSE(parse_train_deck_options({"--cars", "2"}).options.vectors);
  EXPECT_FALSE(parse_train_deck_options({"--cars", "2"}).options.g_matrix);
  EXPECT_EQ(p.output, "t.dat");
  EXPECT_TRUE(parse_train_deck_options({"--help"}).help);
  const auto eq = parse_train_deck_options({"--cars=4", "--nfreq=1e2", "--output=t.dat"});
  EXPECT_TRUE(eq.error.empty()) << eq.error;
  EXPECT_EQ(eq.options.cars, 4);
  EXPECT_EQ(eq.options.nfreq, 100);
  EXPECT_EQ(eq.output, "t.dat");
  EXPECT_EQ(parse_train_deck_options({"--cars"}).error, "option --cars needs a value");
}

TEST(TrainDeckOptions, RejectsBadValues) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {},  // --cars is required
           {"--cars"},
           {"--cars", "0"},
           {"--cars", "2.5"},
           {"--cars", "x"},
           {"--cars", "3", "--coupler-stiffness", "-1"},
           {"--cars", "3", "--coupler-stiffness", "nan"},
           {"--cars", "3", "--car-length", "40"},
           {"--cars", "3", "--nfreq", "0"},
           {"--cars", "3", "--frobnicate"},
           {"--cars", "3", "deck.dat"}}) {
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_NE(parse_train_deck_options(args).error, "") << joined;
  }
  std::ostringstream out, err;
  EXPECT_EQ(run_train_deck_command({"--cars", "0"}, out, err), 1);
  EXPECT_EQ(out.str(), "");
  EXPECT_NE(err.str().find("--cars needs a positive whole number"), std::string::npos) << err.str();
}

TEST(TrainDeckCommand, WritesTheDeckToStdoutOrAFileWhole) {
  deckgen::TrainDeckOptions o;
  o.cars = 4;
  o.nfreq = 20;
  std::ostringstream out, err;
  ASSERT_EQ(run_train_deck_command({"--cars", "4", "--nfreq", "20"}, out, err), 0) << err.str();
  EXPECT_EQ(out.str(), deckgen::train_deck(o));
  TempFolder dir;
  const fs::path file = dir / "t.dat";
  std::ostringstream out2, err2;
  ASSERT_EQ(run_train_deck_command({"--cars", "4", "--nfreq", "20", "-o", file.string()}, out2, err2), 0);
  EXPECT_EQ(out2.str(), "");
  EXPECT_EQ(testing::read_file(file.string()), deckgen::train_deck(o));
  // A folder that does not exist: a data-file error and nothing left behind.
  std::ostringstream out3, err3;
  EXPECT_EQ(run_train_deck_command({"--cars", "2", "-o", (dir / "no" / "t.dat").string()}, out3, err3), 2);
  EXPECT_FALSE(fs::exists(dir / "no"));
}

TEST(TrainDeckRun, OneCarHasSampleProblem1sEigenvalues) {
  TempFolder dir;
  const DeckRun sp1 = run_deck(fs::path(DYNALIST_SOURCE_DIR) / "decks/sample1.dat", dir, "sp1");
  ASSERT_EQ(sp1.status, 0) << sp1.output;
  const DeckRun one = run_deck(generate(dir, "one", "--cars 1"), dir, "one");
  ASSERT_EQ(one.status, 0) << one.output;
  const auto expected = eigenvalues(case_of(sp1.json, 3)), actual = eigenvalues(case_of(one.json, 3));
  ASSERT_EQ(expected.size(), 32u);  // Appendix C: 16 degrees of freedom
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_LE(std::abs(actual[i] - expected[i]), 1e-9 * std::abs(expected[i])) << "mode " << i + 1;
}

std::string listing_of(const TempFolder& dir, const std::string& stem) {
  std::ifstream in(dir / (stem + ".lst"));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

long count_of(const std::string& text, const std::string& what) {
  long n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The system eigenvector printout only with --vectors, G by rows only with --g-matrix; with both,
// the listing has Sample Problem 1's printout, without them the eigenvalue table alone.
TEST(TrainDeckRun, SystemEigenvectorsArePrintedOnlyWithVectors) {
  TempFolder dir;
  const DeckRun sp1 = run_deck(fs::path(DYNALIST_SOURCE_DIR) / "decks/sample1.dat", dir, "sp1");
  ASSERT_EQ(sp1.status, 0) << sp1.output;
  const DeckRun tables = run_deck(generate(dir, "tables", "--cars 1"), dir, "tables");
  ASSERT_EQ(tables.status, 0) << tables.output;
  const DeckRun vectors = run_deck(generate(dir, "vectors", "--cars 1 --vectors --g-matrix"), dir, "vectors");
  ASSERT_EQ(vectors.status, 0) << vectors.output;
  const std::string g = "THE CONSTRAINT MATRIX (G) LISTED BY ROWS.";
  const std::string printout = "*** SYSTEM EIGENVECTORS ***", table = "*** SYSTEM EIGENVALUES ***";
  const std::string l_sp1 = listing_of(dir, "sp1"), l_tables = listing_of(dir, "tables"),
                    l_vectors = listing_of(dir, "vectors");
  ASSERT_EQ(count_of(l_sp1, printout), 1);
  EXPECT_EQ(count_of(l_vectors, printout), 1);
  EXPECT_EQ(count_of(l_tables, printout), 0);
  EXPECT_EQ(count_of(l_vectors, "U-SYSTEM (PHYSICAL) EIGENVECTORS"), count_of(l_sp1, "U-SYSTEM (PHYSICAL) EIGENVECTORS"));
  EXPECT_EQ(count_of(l_tables, "U-SYSTEM (PHYSICAL) EIGENVECTORS"), 0);
  EXPECT_EQ(count_of(l_tables, table), 1);
  EXPECT_EQ(count_of(l_vectors, table), 1);
  EXPECT_LT(l_tables.size(), l_vectors.size());
  EXPECT_EQ(count_of(l_sp1, g), 1);
  EXPECT_EQ(count_of(l_vectors, g), 1);
  EXPECT_EQ(count_of(l_tables, g), 0);
}

TEST(TrainDeckRun, ThreeCarsRunCleanWithTheStatedSizes) {
  TempFolder dir;
  const fs::path deck = generate(dir, "three", "--cars 3");
  std::string check;
  EXPECT_EQ(testing::run_command(std::string(DYNALIST_BINARY) + " --check " + quote(deck), check), 0) << check;
  const DeckRun r = run_deck(deck, dir, "three");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output, "") << "no warnings expected";
  deckgen::TrainDeckOptions o;
  o.cars = 3;
  const deckgen::TrainSizes s = deckgen::train_sizes(o);
  const auto& syn = case_of(r.json, 3);
  EXPECT_EQ(syn.at("nu"), s.nuncot);
  EXPECT_EQ(syn.at("nrowg"), s.nrowg);
  EXPECT_EQ(syn.at("dependent_p").size(), static_cast<std::size_t>(s.nrowg));
  EXPECT_EQ(syn.at("components").size(), static_cast<std::size_t>(s.components));
  EXPECT_EQ(syn.at("eigenvalues").size(), static_cast<std::size_t>(2 * s.nindep));
  // A coupled train of stable cars stays stable at SP1's speed with these couplers.
  for (const cplx& e : eigenvalues(syn)) EXPECT_LT(e.real(), 0) << e;
  const auto& shake = case_of(r.json, 4);
  ASSERT_EQ(shake.at("frequency_response").size(), 9u);  // 3 LOOK per car
  EXPECT_EQ(shake.at("frequency_response").at(0).at("freq_hz").size(), 151u);  // NFREQ divisions
  EXPECT_TRUE(shake.contains("periodic"));
}

TEST(TrainDeckRun, ZeroCouplerDecouplesIntoCopiesOfSampleProblem1) {
  TempFolder dir;
  const DeckRun sp1 = run_deck(fs::path(DYNALIST_SOURCE_DIR) / "decks/sample1.dat", dir, "sp1");
  ASSERT_EQ(sp1.status, 0) << sp1.output;
  constexpr int kCars = 3;
  const DeckRun r = run_deck(generate(dir, "free", "--cars 3 --coupler-stiffness 0 --coupler-damping 0 --no-periodic"),
                         dir, "free");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto car = eigenvalues(case_of(sp1.json, 3));
  auto train = eigenvalues(case_of(r.json, 3));
  ASSERT_EQ(train.size(), kCars * car.size());
  // Each SP1 eigenvalue kCars times: match every one to its nearest eigenvalue not yet taken.
  std::vector<bool> taken(train.size(), false);
  for (int copy = 0; copy < kCars; ++copy)
    for (const cplx& e : car) {
      std::size_t best = train.size();
      for (std::size_t j = 0; j < train.size(); ++j)
        if (!taken[j] && (best == train.size() || std::abs(train[j] - e) < std::abs(train[best] - e))) best = j;
      ASSERT_LT(best, train.size());
      taken[best] = true;
      EXPECT_LE(std::abs(train[best] - e), 1e-8 * std::abs(e)) << "SP1 eigenvalue " << e << " copy " << copy + 1;
    }
}

}  // namespace
}  // namespace dynalist::cli
