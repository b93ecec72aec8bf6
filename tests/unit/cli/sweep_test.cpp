// dynalist sweep: a suspended wheelset against its Hurwitz critical speed, Sample Problem 1
// against the normal run, sensitivities against central differences, thread independence; the
// sparse system path against the dense one on short trains and the wheelset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "dynalist/cli/sweep.hpp"
#include "dynalist/deck/deck.hpp"
#include "dynalist/deckgen/train_deck.hpp"
#include "dynalist/plot/root_locus.hpp"
#include "support/build_kind.hpp"

namespace dynalist::cli {
namespace {

// The wheelset of the test: mass m, yaw inertia I, creep f, cone lambda, radius r0, half gauge L0.
struct Wheelset {
  double m = 100, inertia = 500, f = 1e5, cone = 0.05, r0 = 1.5, l0 = 2.354, ky = 1e4, kpsi = 1e4;
};

std::string field(double v, int width) {
  char b[64];
  std::snprintf(b, sizeof b, "%*.*g", width, 9, v);
  std::string s = b;
  if (s.find_first_of(".eE") == std::string::npos) s += ".";
  while (static_cast<int>(s.size()) > width && s.front() == ' ') s.erase(0, 1);
  return std::string(static_cast<std::size_t>(std::max(0, width - static_cast<int>(s.size()))), ' ') + s;
}
std::string ints(std::initializer_list<int> v) {
  std::string s;
  for (int i : v) {
    char b[8];
    std::snprintf(b, sizeof b, "%5d", i);
    s += b;
  }
  return s;
}

// One COMGEN node free in y and theta-z: wheelset element, grounded lateral and yaw springs, mass.
std::string wheelset_deck(const Wheelset& w, double velocity = 100) {
  const bool springs = w.ky != 0 || w.kpsi != 0;
  std::ostringstream d;
  d << " SUSPENDED WHEELSET\n $START NTYPE=1,$END\n $COMPO COMNAM=1.00,NU=2,NCON=2,NFREE=0,IGEN=1,$END\n";
  d << ints({1, 0, 0, 1, springs ? 2 : 0, 1}) << "\n";
  d << ints({1}) << field(0, 15) << field(0, 15) << field(0, 15) << "\n";
  d << ints({1, 1, 0, 1, 1, 1, 0}) << "\n";
  d << ints({1, 0, 1, 0, 0, 0, 2}) << "\n";
  d << ints({1}) << field(2 * w.l0, 10) << field(w.r0, 10) << field(w.cone, 10) << field(w.f, 10) << field(velocity, 10)
    << "\n";
  if (springs) {
    d << ints({1, 1, 0, 0, 2}) << field(w.ky, 15) << field(0, 15) << "\n";
    d << ints({2, 1, 0, 0, 6}) << field(w.kpsi, 15) << field(0, 15) << "\n";
  }
  d << ints({1}) << field(0, 10) << field(w.m, 10) << field(0, 10) << field(0, 10) << field(0, 10) << field(w.inertia, 10)
    << "\n";
  d << ints({1, 0, 1, 0, 0, 0, 2}) << "\n";
  d << " $START NTYPE=3,$END\n $SYN NCOMP=1,PRENAM(1)=1.,NROWG=0,$END\n $START NTYPE=5,$END\n";
  return d.str();
}

// Hurwitz determinant of det(M s^2 + C s + K) for the wheelset of docs/theory.md:
// C = diag(2f/V, 2f L0^2/V), K = [[ky, -2f], [2 f lambda L0 / r0, kpsi]].
double hurwitz(const Wheelset& w, double v) {
  const double a = 2 * w.f / v, b = 2 * w.f * w.l0 * w.l0 / v;
  const double a4 = w.m * w.inertia, a3 = w.m * b + a * w.inertia, a2 = w.m * w.kpsi + a * b + w.ky * w.inertia;
  const double a1 = a * w.kpsi + b * w.ky, a0 = w.ky * w.kpsi + 4 * w.f * w.f * w.cone * w.l0 / w.r0;
  return a3 * a2 * a1 - a4 * a1 * a1 - a0 * a3 * a3;
}
double hurwitz_critical(const Wheelset& w, double lo, double hi) {
  EXPECT_GT(hurwitz(w, lo), 0);
  EXPECT_LT(hurwitz(w, hi), 0);
  for (int k = 0; k < 200 && hi - lo > 1e-13 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hurwitz(w, mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<deck::Case> parse(const std::string& text) {
  Diagnostics diags;
  return deck::parse_deck(text, "test.dat", diags).cases;
}

solve::CriticalSpeed critical(const std::vector<deck::Case>& cases, double v0, double v1, int steps, double tol,
                              unsigned threads = 1) {
  solve::SweepEvaluator eval = [&](double v) { return sweep_sample(cases, v); };
  return solve::find_critical_speed(eval, solve::run_sweep(eval, solve::velocity_grid(v0, v1, steps), threads), tol);
}
// The same by the sparse system path, the `count` least-damped modes at each speed.
solve::CriticalSpeed sparse_critical(const std::vector<deck::Case>& cases, int count, double v0, double v1, int steps,
                                     double tol, unsigned threads = 1) {
  solve::SweepEvaluator eval = [&](double v) { return sparse_sweep_sample(cases, v, count); };
  return solve::find_critical_speed(eval, solve::run_sweep(eval, solve::velocity_grid(v0, v1, steps), threads), tol);
}

TEST(SweepWheelset, CriticalSpeedMatchesHurwitz) {
  const Wheelset w;
  const double truth = hurwitz_critical(w, 20, 200);
  const auto c = critical(parse(wheelset_deck(w)), 20, 200, 18, 1e-9);
  ASSERT_EQ(c.kind, solve::CriticalSpeed::Kind::critical);
  EXPECT_NEAR(c.velocity / truth, 1.0, 1e-6) << c.velocity << " vs " << truth;
  // At the neutral point the pair is on the imaginary axis: Re ~ 0 relative to |lambda|.
  EXPECT_LT(std::abs(c.eigenvalue.real()), 1e-5 * std::abs(c.eigenvalue));
  EXPECT_GT(c.frequency_hz, 0);
  ASSERT_FALSE(c.principal_u.empty());
}

TEST(SweepWheelset, CriticalSpeedOfASecondWheelset) {
  Wheelset w;
  w.ky = 1e3;
  w.kpsi = 1e5;
  w.inertia = 500;
  const double truth = hurwitz_critical(w, 30, 300);
  const auto c = critical(parse(wheelset_deck(w)), 30, 300, 27, 1e-9);
  ASSERT_EQ(c.kind, solve::CriticalSpeed::Kind::critical);
  EXPECT_NEAR(c.velocity / truth, 1.0, 1e-6) << c.velocity << " vs " << truth;
}

TEST(SweepWheelset, UnsprungWheelsetIsUnstableAtEverySpeed) {
  Wheelset w;
  w.ky = 0;
  w.kpsi = 0;
  EXPECT_LT(hurwitz(w, 50), 0);
  const auto c = critical(parse(wheelset_deck(w)), 10, 500, 10, 1e-6);
  EXPECT_EQ(c.kind, solve::CriticalSpeed::Kind::unstable_everywhere);
}

TEST(SweepWheelset, StableRangeBelowTheCriticalSpeed) {
  const Wheelset w;
  const double truth = hurwitz_critical(w, 20, 200);
  const auto c = critical(parse(wheelset_deck(w)), 10, 0.9 * truth, 8, 1e-6);
  EXPECT_EQ(c.kind, solve::CriticalSpeed::Kind::stable);
}

TEST(SweepWheelset, VelocityOverrideReachesTheWheelsetCard) {
  const auto cases = parse(wheelset_deck(Wheelset{}, 100));
  // The same deck written at 70 and the 100 deck swept to 70 are the same system.
  const auto at70 = parse(wheelset_deck(Wheelset{}, 70));
  const auto a = sweep_sample(cases, 70), b = sweep_sample(at70, 70);
  ASSERT_EQ(a.eigenvalues.size(), b.eigenvalues.size());
  for (int k = 0; k < a.eigenvalues.size(); ++k) EXPECT_EQ(a.eigenvalues(k), b.eigenvalues(k));
}

// Central differences of the eigenvalue through the whole pipeline (component modes re-solved).
void check_sensitivities(const std::vector<deck::Case>& cases, double v, int column, std::size_t max_checked) {
  const auto base = sweep_sample(cases, v);
  const auto sens = sensitivities(cases, v, column);
  ASSERT_FALSE(sens.empty());
  for (std::size_t k = 1; k < sens.size(); ++k) EXPECT_GE(std::abs(sens[k - 1].relative), std::abs(sens[k].relative));
  const cplx l0 = base.eigenvalues(column);
  const CVec u0 = base.u_vectors.col(column);
  std::size_t checked = 0;
  for (const auto& s : sens) {
    if (checked >= max_checked) break;
    // Differences of the eigenvalue lose digits when the effect is tiny; check the ones that matter.
    if (std::abs(s.derivative * s.parameter.value) < 1e-4 * std::abs(l0)) continue;
    ++checked;
    const double h = 1e-4 * std::abs(s.parameter.value);
    auto at = [&](double value) {
      std::vector<deck::Case> c = cases;
      request::parameter_ref(c, s.parameter) = value;
      const auto smp = sweep_sample(c, v);
      int best = 0;
      double cost = 1e300;
      for (int j = 0; j < smp.eigenvalues.size(); ++j) {
        const double cj = solve::tracking_cost(l0, u0, smp.eigenvalues(j), smp.u_vectors.col(j));
        if (cj < cost) { cost = cj; best = j; }
      }
      return smp.eigenvalues(best);
    };
    const cplx fd = (at(s.parameter.value + h) - at(s.parameter.value - h)) / (2 * h);
    EXPECT_LT(std::abs(fd - s.derivative) / std::abs(fd), 1e-5) << s.parameter.name << ": " << s.derivative << " vs " << fd;
  }
  EXPECT_GE(checked, std::min<std::size_t>(2, sens.size()));
}

TEST(SweepSensitivity, WheelsetMatchesCentralDifferences) {
  const auto cases = parse(wheelset_deck(Wheelset{}));
  const auto c = critical(cases, 20, 200, 18, 1e-8);
  ASSERT_EQ(c.kind, solve::CriticalSpeed::Kind::critical);
  const auto sens = sensitivities(cases, c.velocity, c.column);
  EXPECT_EQ(sens.size(), 4u);  // two springs, My, Izz
  check_sensitivities(cases, c.velocity, c.column, 10);
}

std::string sample1_path() { return std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat"; }
std::vector<deck::Case> sample1() {
  Diagnostics diags;
  return deck::read_deck(sample1_path(), diags).cases;
}

TEST(SweepSample1, SensitivitiesMatchCentralDifferences) {
  const auto cases = sample1();
  const auto s = sweep_sample(cases, 450);
  // The least-damped mode at 450.
  int col = 0;
  for (int j = 1; j < s.eigenvalues.size(); ++j)
    if (solve::damping_ratio(s.eigenvalues(j)) < solve::damping_ratio(s.eigenvalues(col))) col = j;
  check_sensitivities(cases, 450, col, 6);
}

TEST(SweepSample1, ResultsDoNotDependOnThreadCount) {
  const auto cases = sample1();
  solve::SweepEvaluator eval = [&](double v) { return sweep_sample(cases, v); };
  const auto grid = solve::velocity_grid(50, 600, 11);
  const auto a = solve::run_sweep(eval, grid, 1), b = solve::run_sweep(eval, grid, 2);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_EQ(a.column, b.column);
  for (std::size_t k = 0; k < a.samples.size(); ++k) EXPECT_EQ(a.samples[k].eigenvalues, b.samples[k].eigenvalues);
}

TEST(SweepSample1, CriticalSpeedAgreesWithRunsEitherSide) {
  const auto cases = sample1();
  const auto c = critical(cases, 50, 600, 55, 1e-6, 2);
  auto max_re = [&](double v) {
    const auto s = sweep_sample(cases, v);
    double m = -1e300;
    for (int j = 0; j < s.eigenvalues.size(); ++j)
      m = std::max(m, s.eigenvalues(j).real() / std::max(std::abs(s.eigenvalues(j)), 1e-300));
    return m;
  };
  if (c.kind == solve::CriticalSpeed::Kind::critical) {
    EXPECT_GT(c.velocity, 50);
    EXPECT_LT(c.velocity, 600);
    EXPECT_LE(max_re(c.velocity * (1 - 1e-4)), 1e-10);
    EXPECT_GT(max_re(c.velocity * (1 + 1e-4)), 1e-10);
  } else if (c.kind == solve::CriticalSpeed::Kind::stable) {
    for (double v : {50.0, 200.0, 450.0, 600.0}) EXPECT_LE(max_re(v), 1e-10) << v;
  } else {
    for (double v : {50.0, 600.0}) EXPECT_GT(max_re(v), 1e-10) << v;
  }
}

// The sweep point at the deck's own 450 ft/s gives the normal run's Segment 3 eigenvalues.
TEST(SweepSample1, PointAt450ReproducesTheNormalRun) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("dynalist_sweep_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string json = (dir / "run.json").string();
  const std::string cmd = std::string("cd '") + dir.string() + "' && '" + DYNALIST_BINARY + "' --no-plots --json '" + json +
                          "' -o '" + (dir / "run.lst").string() + "' '" + sample1_path() + "' >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream f(json);
  const nlohmann::json j = nlohmann::json::parse(f);
  fs::remove_all(dir);
  const nlohmann::json* seg3 = nullptr;
  for (const auto& c : j.at("cases"))
    if (c.value("ntype", 0) == 3) seg3 = &c;
  ASSERT_NE(seg3, nullptr);
  const auto s = sweep_sample(sample1(), 450);
  const auto& values = seg3->at("eigenvalues");
  ASSERT_EQ(static_cast<long>(values.size()), static_cast<long>(s.eigenvalues.size()));
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto& ev = values[k];
    EXPECT_EQ(ev.at(0).get<double>(), s.eigenvalues(static_cast<Eigen::Index>(k)).real()) << k;
    EXPECT_EQ(ev.at(1).get<double>(), s.eigenvalues(static_cast<Eigen::Index>(k)).imag()) << k;
  }
}

// The column of `s` nearest lambda.
int nearest_column(const solve::SweepSample& s, cplx lambda) {
  int best = 0;
  for (int j = 1; j < s.eigenvalues.size(); ++j)
    if (std::abs(s.eigenvalues(j) - lambda) < std::abs(s.eigenvalues(best) - lambda)) best = j;
  return best;
}

// The wheelset (NFREE=0: the dense system is the sparse one, so the dense sensitivities are exact
// too): 10 modes asked, its 4 tracked; the Hurwitz speed, and the dense sensitivities.
TEST(SweepSparse, WheelsetMatchesHurwitzAndTheDenseSensitivities) {
  const Wheelset w;
  const auto cases = parse(wheelset_deck(w));
  const double truth = hurwitz_critical(w, 20, 200);
  const auto s = sparse_critical(cases, 10, 20, 200, 18, 1e-9);
  ASSERT_EQ(s.kind, solve::CriticalSpeed::Kind::critical);
  EXPECT_EQ(s.sample.eigenvalues.size(), 4);
  EXPECT_NEAR(s.velocity / truth, 1.0, 1e-6) << s.velocity << " vs " << truth;
  EXPECT_LT(std::abs(s.eigenvalue.real()), 1e-5 * std::abs(s.eigenvalue));

  const double v = s.velocity;
  const auto dense = sweep_sample(cases, v), sparse = sparse_sweep_sample(cases, v, 10);
  const int dc = nearest_column(dense, s.eigenvalue), sc = nearest_column(sparse, s.eigenvalue);
  EXPECT_LT(std::abs(dense.eigenvalues(dc) - sparse.eigenvalues(sc)), 1e-9 * std::abs(s.eigenvalue));
  const auto sd = sensitivities(cases, v, dc), ss = sparse_sensitivities(cases, v, sc, 10);
  ASSERT_EQ(sd.size(), 4u);
  ASSERT_EQ(ss.size(), sd.size());
  for (std::size_t k = 0; k < sd.size(); ++k) {
    EXPECT_EQ(ss[k].parameter.name, sd[k].parameter.name);
    EXPECT_LT(std::abs(ss[k].derivative - sd[k].derivative), 1e-7 * std::abs(sd[k].derivative))
        << sd[k].parameter.name << ": " << ss[k].derivative << " vs " << sd[k].derivative;
  }
}

std::vector<deck::Case> train(int cars, double coupler_stiffness) {
  deckgen::TrainDeckOptions o;
  o.cars = cars;
  o.coupler_stiffness = coupler_stiffness;
  o.nfreq = 2;
  o.periodic = false;
  return parse(deckgen::train_deck(o));
}

// Short trains, soft and stiff couplers: the sparse sweep's critical speed, mode and eigenvalue
// are the dense sweep's (their final brackets overlap: both hold the root), and at a grid speed
// its modes are the dense solve's rightmost ones.
TEST(SweepSparse, ShortTrainsMatchTheDenseSweep) {
  const int cars = testing::kSanitizedBuild ? 1 : 2;
  const double tol = testing::kSanitizedBuild ? 1e-4 : 1e-5;
  const std::vector<double> stiffness = testing::kSanitizedBuild ? std::vector<double>{1e5} : std::vector<double>{1e5, 1e6};
  for (double k : stiffness) {
    const auto cases = train(cars, k);
    const auto d = critical(cases, 620, 640, 1, tol, 2);
    const auto s = sparse_critical(cases, 10, 620, 640, 1, tol, 2);
    ASSERT_EQ(d.kind, solve::CriticalSpeed::Kind::critical) << k;
    ASSERT_EQ(s.kind, solve::CriticalSpeed::Kind::critical) << k;
    EXPECT_NEAR(s.velocity / d.velocity, 1.0, tol) << k << ": " << s.velocity << " vs " << d.velocity;
    EXPECT_LT(s.bracket_lo, d.bracket_hi) << k;
    EXPECT_LT(d.bracket_lo, s.bracket_hi) << k;
    EXPECT_LT(std::abs(s.eigenvalue - d.eigenvalue), 1e2 * tol * std::abs(d.eigenvalue)) << k;
    EXPECT_EQ(s.principal_u, d.principal_u) << k;

    const auto dense = sweep_sample(cases, 300), sparse = sparse_sweep_sample(cases, 300, 10);
    ASSERT_EQ(sparse.eigenvalues.size(), 10);
    std::vector<double> re(dense.eigenvalues.size());
    for (int j = 0; j < dense.eigenvalues.size(); ++j) re[static_cast<std::size_t>(j)] = dense.eigenvalues(j).real();
    std::sort(re.begin(), re.end(), std::greater<>());
    for (int j = 0; j < 10; ++j) {
      const cplx l = sparse.eigenvalues(j);
      EXPECT_LT(std::abs(dense.eigenvalues(nearest_column(dense, l)) - l), 1e-8 * std::abs(l)) << k << " mode " << j;
      EXPECT_NEAR(l.real(), re[static_cast<std::size_t>(j)], 1e-8 * std::abs(l)) << k << " mode " << j;
    }
  }
}

// The sparse points computed on two threads are the same bits as on one (ARPACK takes turns).
TEST(SweepSparse, ResultsDoNotDependOnThreadCount) {
  const auto cases = train(testing::kSanitizedBuild ? 1 : 2, 1e5);
  solve::SweepEvaluator eval = [&](double v) { return sparse_sweep_sample(cases, v, 8); };
  const auto grid = solve::velocity_grid(300, 1000, 3);
  const auto a = solve::run_sweep(eval, grid, 1), b = solve::run_sweep(eval, grid, 2);
  EXPECT_EQ(a.column, b.column);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_EQ(a.samples[k].eigenvalues, b.samples[k].eigenvalues);
    EXPECT_EQ(a.samples[k].u_vectors, b.samples[k].u_vectors);
  }
}

// Sensitivities of the sparse path on a train against central differences of its eigenvalue.
TEST(SweepSparse, TrainSensitivitiesMatchCentralDifferences) {
  const auto cases = train(testing::kSanitizedBuild ? 1 : 2, 1e5);
  const double v = 600;
  const auto base = sparse_sweep_sample(cases, v, 6);
  const auto sens = sparse_sensitivities(cases, v, 0, 6);
  ASSERT_FALSE(sens.empty());
  const cplx l0 = base.eigenvalues(0);
  int checked = 0;
  for (const auto& s : sens) {
    if (checked >= 3) break;
    ++checked;
    const double h = 1e-4 * std::abs(s.parameter.value);
    auto at = [&](double value) {
      std::vector<deck::Case> c = cases;
      request::parameter_ref(c, s.parameter) = value;
      const auto smp = sparse_sweep_sample(c, v, 6);
      return smp.eigenvalues(nearest_column(smp, l0));
    };
    const cplx fd = (at(s.parameter.value + h) - at(s.parameter.value - h)) / (2 * h);
    EXPECT_LT(std::abs(fd - s.derivative) / std::abs(fd), 1e-5) << s.parameter.name << ": " << s.derivative << " vs " << fd;
  }
  EXPECT_EQ(checked, 3);
}

// The whole command on a wheelset deck file: summary, CSV rows, JSON critical speed, plots, and
// no tape written anywhere near the deck.
// A fresh folder (named after `name` and the process) holding the wheelset deck as ws.dat.
std::filesystem::path wheelset_folder(const std::string& name, const Wheelset& w) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "ws.dat") << wheelset_deck(w);
  return dir;
}

TEST(SweepCommand, WritesTablesAndPlotsAndNoTapes) {
  namespace fs = std::filesystem;
  const Wheelset w;
  const fs::path dir = wheelset_folder("dynalist_sweep_cmd", w);
  std::ostringstream out, err;
  const int steps = 12;
  const int rc = run_sweep_command({"--from", "20", "--to", "200", "--steps", std::to_string(steps), "--tolerance", "1e-8",
                                    "--json", (dir / "s.json").string(), "--csv", (dir / "s.csv").string(), "--plots",
                                    (dir / "p.pdf").string(), "--length-unit", "m", (dir / "ws.dat").string()},
                                   out, err);
  ASSERT_EQ(rc, 0) << err.str();
  std::ifstream jf(dir / "s.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  EXPECT_EQ(j.at("critical").at("kind"), "critical");
  EXPECT_EQ(j.at("velocity_unit"), "m/s");
  EXPECT_EQ(j.at("system_method"), "dense");
  EXPECT_EQ(j.at("modes_tracked"), 4);
  EXPECT_FALSE(j.contains("least_damped"));
  const auto& bracket = j.at("critical").at("bracket");
  auto g9 = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return std::string(b);
  };
  const std::string critical_line = " CRITICAL SPEED " + g9(j.at("critical").at("velocity").get<double>()) + " M/S (MODE " +
                           std::to_string(j.at("critical").at("mode").get<int>()) + ", BRACKET " + g9(bracket.at(0)) +
                           " - " + g9(bracket.at(1)) + " M/S)\n";
  EXPECT_NE(out.str().find(" VELOCITY 20 TO 200 M/S IN 12 STEPS, 4 SYSTEM MODES TRACKED\n"
                           " SYSTEM METHOD DENSE: EVERY SYSTEM MODE AT EACH SPEED\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find(critical_line), std::string::npos) << critical_line << out.str();
  EXPECT_NEAR(j.at("critical").at("velocity").get<double>() / hurwitz_critical(w, 20, 200), 1.0, 1e-6);
  EXPECT_EQ(j.at("modes").size(), static_cast<std::size_t>((steps + 1) * 4));
  std::ifstream cf(dir / "s.csv");
  int lines = 0;
  for (std::string line; std::getline(cf, line);) ++lines;
  EXPECT_EQ(lines, 1 + (steps + 1) * 4);
  EXPECT_GT(fs::file_size(dir / "p.pdf"), 1000u);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().rfind("TAPE", 0), std::string::npos) << e.path();
  fs::remove_all(dir);
  EXPECT_EQ(run_sweep_command({"--from", "-1", "--to", "5", "x.dat"}, out, err), 1);
}

// The outputs are checked before the sweep: one over the deck or two that are one file is a usage
// error (1), a folder or a missing folder a write error (2); the deck is intact and nothing is written.
TEST(SweepCommand, OutputsOverTheDeckOrOneAnotherAreRefusedBeforeTheSweep) {
  namespace fs = std::filesystem;
  const fs::path dir = wheelset_folder("dynalist_sweep_outputs", Wheelset{});
  const std::string deck = (dir / "ws.dat").string();
  std::ifstream original_file(deck);
  const std::string original((std::istreambuf_iterator<char>(original_file)), std::istreambuf_iterator<char>());
  fs::create_symlink("ws.dat", dir / "link.dat");
  fs::create_directory(dir / "folder");
  const auto sweep = [&](std::vector<std::string> args, std::string& message) {
    std::ostringstream out, err;
    for (const std::string a : {"--quiet", "--from", "20", "--to", "200", "--steps", "2"}) args.insert(args.end() - 1, a);
    const int rc = run_sweep_command(args, out, err);
    message = err.str();
    return rc;
  };
  const std::string j = (dir / "s.json").string(), c = (dir / "s.csv").string(), link = (dir / "link.dat").string();
  std::string m;
  EXPECT_EQ(sweep({"--json", deck, deck}, m), 1);
  EXPECT_EQ(m, "dynalist sweep: error: --json " + deck + " is the deck file " + deck +
                   " itself (the same file): the JSON results would overwrite the deck\n");
  EXPECT_EQ(sweep({"--csv", link, deck}, m), 1);
  EXPECT_NE(m.find("--csv " + link + " is the deck file"), std::string::npos) << m;
  EXPECT_EQ(sweep({"--json", j, "--csv", (dir / "." / "s.json").string(), deck}, m), 1);
  EXPECT_EQ(m, "dynalist sweep: error: --json " + j + " and --csv " + (dir / "." / "s.json").string() +
                   " are the same file: the JSON results and the CSV table would overwrite each other\n");
  EXPECT_EQ(sweep({"--json", (dir / "folder").string(), deck}, m), 2);
  EXPECT_NE(m.find("folder: error: cannot write: Is a directory"), std::string::npos) << m;
  EXPECT_EQ(sweep({"--csv", (dir / "missing" / "s.csv").string(), deck}, m), 2);
  EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  EXPECT_EQ(sweep({"--plots", (dir / "p.png").string(), deck}, m), 2);
  EXPECT_NE(m.find("plot path must end in .pdf"), std::string::npos) << m;
  std::ifstream after_file(deck);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(after_file)), std::istreambuf_iterator<char>()), original);
  EXPECT_FALSE(fs::exists(j));
  EXPECT_TRUE(fs::is_empty(dir / "folder"));
  fs::remove_all(dir);
}

// The command by the sparse path: the method in the summary and the JSON, the Hurwitz speed, the
// sensitivities of the sparse pencil.
TEST(SweepCommand, SparseMethodSaysSoAndFindsTheSameSpeed) {
  namespace fs = std::filesystem;
  const Wheelset w;
  const fs::path dir = wheelset_folder("dynalist_sweep_sparse", w);
  std::ostringstream out, err;
  const int rc = run_sweep_command({"--system-method", "sparse", "--least-damped=3", "--from", "20", "--to", "200", "--steps",
                                    "12", "--tolerance", "1e-8", "--quiet", "--json", (dir / "s.json").string(),
                                    (dir / "ws.dat").string()},
                                   out, err);
  ASSERT_EQ(rc, 0) << err.str();
  std::ifstream jf(dir / "s.json");
  const nlohmann::json j = nlohmann::json::parse(jf);
  fs::remove_all(dir);
  EXPECT_EQ(j.at("system_method"), "sparse");
  EXPECT_EQ(j.at("least_damped"), 3);
  EXPECT_EQ(j.at("modes_tracked"), 3);  // the pair and the first member of the next pair
  EXPECT_EQ(j.at("modes").size(), 13u * 3u);
  EXPECT_EQ(j.at("critical").at("kind"), "critical");
  EXPECT_NEAR(j.at("critical").at("velocity").get<double>() / hurwitz_critical(w, 20, 200), 1.0, 1e-6);
  EXPECT_EQ(j.at("sensitivities").size(), 4u);
  EXPECT_NE(out.str().find(" VELOCITY 20 TO 200 LENGTH UNITS/S IN 12 STEPS, 3 SYSTEM MODES TRACKED\n"
                           " SYSTEM METHOD SPARSE: THE 3 LEAST-DAMPED MODES AT EACH SPEED\n"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find(" SENSITIVITY OF THE CRITICAL MODE"), std::string::npos) << out.str();
  EXPECT_EQ(err.str(), "");
}

// Without --length-unit the 1976 decks' unit is unnamed; a unit not offered is a usage error.
TEST(SweepCommand, DefaultVelocityUnitIsUnnamed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("dynalist_sweep_unit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  { std::ofstream(dir / "ws.dat") << wheelset_deck(Wheelset{}); }
  std::ostringstream out, err;
  ASSERT_EQ(run_sweep_command({"--from", "20", "--to", "40", "--steps", "2", "--json", (dir / "s.json").string(),
                               (dir / "ws.dat").string()},
                              out, err),
            0)
      << err.str();
  std::ifstream jf(dir / "s.json");
  EXPECT_EQ(nlohmann::json::parse(jf).at("velocity_unit"), "length units/s");
  fs::remove_all(dir);
  EXPECT_NE(out.str().find(" VELOCITY 20 TO 40 LENGTH UNITS/S IN 2 STEPS"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find(" STABLE OVER THE WHOLE RANGE 20 TO 40 LENGTH UNITS/S\n"), std::string::npos) << out.str();
  EXPECT_EQ(parse_sweep_options({"--length-unit", "yd", "d"}).error, "--length-unit must be 'ft', 'm' or 'in', not 'yd'");
  EXPECT_EQ(parse_sweep_options({"--length-unit=in", "d"}).options.length_unit, "in");
}

TEST(SweepPlots, PointsAreColouredByVelocity) {
  const auto lo = plot::velocity_colour(10, 10, 20), hi = plot::velocity_colour(20, 10, 20);
  EXPECT_EQ(lo.b, 1.0);
  EXPECT_EQ(lo.r, 0.0);
  EXPECT_EQ(hi.r, 1.0);
  EXPECT_EQ(hi.b, 0.0);
  plot::LocusJob job;
  job.title = "T";
  for (int k = 0; k <= 10; ++k) job.points.push_back({10.0 + k, 0, -1.0 + 0.1 * k, 5.0, 0.1});
  std::vector<plot::Raster> pages;
  auto sink = plot::open_raster_sink(pages);
  EXPECT_EQ(plot::render_sweep_plots(job, *sink), 3);
  sink->close();
  ASSERT_EQ(pages.size(), 3u);
  for (std::size_t page : {0u, 1u}) {  // the zoomed root locus and the full one
    int red = 0, blue = 0;
    for (std::uint32_t px : pages[page].pixels) {
      if (px == 0xFF0000u) ++red;
      if (px == 0x0000FFu) ++blue;
    }
    EXPECT_GE(red, 10) << page;   // the fastest point
    EXPECT_GE(blue, 10) << page;  // the slowest point
  }
}

TEST(SweepOptions, ParsesAndRejects) {
  auto p = parse_sweep_options({"--from", "50", "--to", "600", "--steps", "11", "--threads", "2", "deck.dat"});
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.from, 50);
  EXPECT_EQ(p.options.to, 600);
  EXPECT_EQ(p.options.steps, 11);
  EXPECT_EQ(p.options.threads, 2u);
  EXPECT_FALSE(parse_sweep_options({"--from", "600", "--to", "50", "d"}).error.empty());
  EXPECT_FALSE(parse_sweep_options({"--steps", "0", "d"}).error.empty());
  EXPECT_FALSE(parse_sweep_options({"--bogus", "d"}).error.empty());
  EXPECT_FALSE(parse_sweep_options({}).error.empty());
  // The main program's forms: --opt=value, and the same message for a missing value.
  p = parse_sweep_options({"--steps=7", "--tolerance=1e-8", "--json=s.json", "d"});
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.steps, 7);
  EXPECT_EQ(p.options.tolerance, 1e-8);
  EXPECT_EQ(p.options.json, "s.json");
  EXPECT_EQ(parse_sweep_options({"d", "--csv"}).error, "option --csv needs a value");
  EXPECT_EQ(parse_sweep_options({"--json", "-", "d"}).error,
            "--json - : the sweep's summary goes to standard output; give --json a file");
  EXPECT_EQ(parse_sweep_options({"--csv=-", "d"}).error,
            "--csv - : the sweep's summary goes to standard output; give --csv a file");
  EXPECT_EQ(parse_sweep_options({"--from", "inf", "d"}).error, "--from needs a number, not 'inf'");
  EXPECT_EQ(parse_sweep_options({"--no-sensitivities=1", "d"}).error, "unknown sweep option --no-sensitivities=1");
  // The system method as a normal run reads it (the same words and messages); 10 modes by default.
  p = parse_sweep_options({"d"});
  EXPECT_EQ(p.options.system_method, SystemMethod::dense);
  p = parse_sweep_options({"--system-method", "sparse", "d"});
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.system_method, SystemMethod::sparse);
  EXPECT_EQ(p.options.least_damped, kSweepLeastDamped);
  p = parse_sweep_options({"--system-method=sparse", "--least-damped", "24", "d"});
  EXPECT_TRUE(p.error.empty()) << p.error;
  EXPECT_EQ(p.options.least_damped, 24);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--system-method=fast", "d.dat"}, {"--system-method=sparse", "--least-damped=-1", "d.dat"},
        {"--least-damped=3", "d.dat"}}) {
    std::vector<std::string> run_args = args;
    EXPECT_EQ(parse_sweep_options(args).error, parse_options(run_args).error) << args.front();
    EXPECT_FALSE(parse_sweep_options(args).error.empty()) << args.front();
  }
  EXPECT_EQ(parse_sweep_options({"--system-method=sparse", "--least-damped=0", "d"}).error,
            "--least-damped must be at least 1 in a sweep (the modes tracked at each speed)");
  std::ostringstream out, err;
  EXPECT_EQ(run_sweep_command({"--least-damped", "4", "d.dat"}, out, err), 1);
  EXPECT_NE(err.str().find("dynalist sweep: error: --least-damped applies to --system-method sparse only"), std::string::npos)
      << err.str();
}

}  // namespace
}  // namespace dynalist::cli
