// The N-car train deck against Sample Problem 1's hand-punched deck (decks/sample1.dat), and
// its cards against the layout rules of Section 3 (columns, counts, G rows, wheelset lags).
// GCC 12's <regex> trips -Wmaybe-uninitialized inside std::function under ASan (a known false
// positive, GCC bug 105562); the test parses deck text with it, so silence it for this file.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynalist/deckgen/train_deck.hpp"

namespace dynalist::deckgen {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string sample1() { return read_text(std::string(DYNALIST_SOURCE_DIR) + "/decks/sample1.dat"); }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Each namelist (from its "$GROUP" card to the card holding "$END") joined into one line, so
// decks that wrap their lists on different columns compare equal; fixed-format cards as they are.
std::vector<std::string> logical_cards(const std::string& text) {
  std::vector<std::string> out;
  bool in_namelist = false;
  for (const auto& line : lines_of(text)) {
    if (in_namelist) {
      out.back() += line.substr(1);
    } else {
      out.push_back(line);
      in_namelist = line.rfind(" $", 0) == 0;
    }
    if (in_namelist && line.find("$END") != std::string::npos) in_namelist = false;
  }
  return out;
}

// The joined text of one namelist group, e.g. "SYN" (the first one in the deck).
std::string group_text(const std::string& deck, const std::string& group) {
  for (const auto& card : logical_cards(deck))
    if (card.rfind(" $" + group + " ", 0) == 0) return card;
  return "";
}

// Values of NAME(k)=v1,v2,... over all its restarts, in subscript order.
std::map<int, std::string> list_values(const std::string& group, const std::string& name) {
  std::map<int, std::string> out;
  const std::regex run("\\b" + name + "\\((\\d+)\\)=([^A-Z$]*)");
  for (auto it = std::sregex_iterator(group.begin(), group.end(), run); it != std::sregex_iterator(); ++it) {
    int k = std::stoi((*it)[1]);
    std::istringstream values((*it)[2].str());
    for (std::string v; std::getline(values, v, ',');)
      if (!v.empty()) out[k++] = v;
  }
  return out;
}

long scalar_value(const std::string& group, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(group, m, std::regex("[ ,]" + name + "=(-?\\d+),"))) return -1;
  return std::stol(m[1]);
}

TEST(Sample1Cards, AreTheComponentCardsOfSample1Deck) {
  const std::string deck = sample1();
  const std::string car(sample1_car_cards()), truck(sample1_truck_cards());
  ASSERT_FALSE(car.empty());
  ASSERT_FALSE(truck.empty());
  EXPECT_EQ(car.rfind(" $COMPO COMNAM=1.00,", 0), 0u);
  EXPECT_EQ(truck.rfind(" $COMPO COMNAM=2.00,", 0), 0u);
  // Verbatim, each right after its $START card.
  EXPECT_NE(deck.find(" $START NTYPE=1,$END\n" + car + " $START NTYPE=1,NEWTAP=1,$END\n" + truck + " $START NTYPE=3,"),
            std::string::npos);
}

TEST(TrainDeck, OneCarWithPlotsAndVectorsIsSampleProblem1) {
  TrainDeckOptions o;
  o.plots = true;
  o.vectors = true;
  o.g_matrix = true;
  const auto expected = logical_cards(sample1()), actual = logical_cards(train_deck(o));
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(actual[i], expected[i]) << "logical card " << i + 1;
}

TEST(TrainDeck, SynthesisAsksForTheEigenvectorAndGPrintoutsOnlyWhenTold) {
  TrainDeckOptions o;
  o.cars = 3;
  const std::string tables = train_deck(o);
  EXPECT_NE(tables.find("\n $START NTYPE=3,INOVEC=1,IMATX=1,$END\n $SYN"), std::string::npos);
  EXPECT_EQ(tables.find("INOVEC"), tables.rfind("INOVEC"));  // set once; START values persist
  EXPECT_EQ(tables.find("IMATX"), tables.rfind("IMATX"));
  o.vectors = true;
  const std::string vectors = train_deck(o);
  EXPECT_EQ(vectors.find("INOVEC"), std::string::npos);
  EXPECT_NE(vectors.find("\n $START NTYPE=3,IMATX=1,$END\n $SYN"), std::string::npos);
  o.vectors = false;
  o.g_matrix = true;
  const std::string g = train_deck(o);
  EXPECT_EQ(g.find("IMATX"), std::string::npos);
  EXPECT_NE(g.find("\n $START NTYPE=3,INOVEC=1,$END\n $SYN"), std::string::npos);
}

TEST(TrainDeck, SizesOfOneCarAreSampleProblem1s) {
  const TrainSizes s = train_sizes(TrainDeckOptions{});
  EXPECT_EQ(s.components, 3);
  EXPECT_EQ(s.nuncot, 23);   // 8 + 7 + 8
  EXPECT_EQ(s.nctots, 20);   // 8 + 4 + 8
  EXPECT_EQ(s.nrowg, 4);
  EXPECT_EQ(s.nindep, 16);   // Appendix C: 32 system eigenvalues
  EXPECT_EQ(s.naxle, 4);
}

TEST(TrainDeck, CardsKeepTheirColumns) {
  TrainDeckOptions o;
  o.cars = 40;
  o.plots = true;
  const auto lines = lines_of(train_deck(o));
  ASSERT_GT(lines.size(), 10u);
  EXPECT_EQ(lines.back(), " $START NTYPE=5,$END");
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    EXPECT_LE(l.size(), 72u) << "card " << i + 1 << ": " << l;
    EXPECT_EQ(l.find('\t'), std::string::npos);
    if (l.find('$') != std::string::npos || l.find('=') != std::string::npos) {
      EXPECT_EQ(l[0], ' ') << "namelist card " << i + 1 << " must leave column 1 blank";
    }
  }
}

TEST(TrainDeck, SynthesisTiesTrucksAndCouplersToCarEnds) {
  for (int cars : {1, 2, 5, 17}) {
    TrainDeckOptions o;
    o.cars = cars;
    const TrainSizes s = train_sizes(o);
    const std::string syn = group_text(train_deck(o), "SYN");
    ASSERT_FALSE(syn.empty());
    EXPECT_EQ(scalar_value(syn, "NCOMP"), s.components);
    EXPECT_EQ(scalar_value(syn, "NROWG"), s.nrowg);
    const auto names = list_values(syn, "PRENAM");
    ASSERT_EQ(static_cast<int>(names.size()), s.components);
    // Sum of component sizes = the system's coordinates (car 7 u / 4 p, truck 8 / 8, coupler 2 / 2).
    int nu = 0, np = 0;
    std::vector<int> first_u;  // 1-based first system u of each component
    for (const auto& [k, name] : names) {
      first_u.push_back(nu + 1);
      if (name == "1.") {
        nu += 7, np += 4;
      } else if (name == "2.") {
        nu += 8, np += 8;
      } else if (name == "3.") {
        nu += 2, np += 2;
      } else {
        ADD_FAILURE() << "unexpected component " << name;
      }
    }
    EXPECT_EQ(nu, s.nuncot);
    EXPECT_EQ(np, s.nctots);
    const auto kdep = list_values(syn, "KDEP");
    EXPECT_EQ(static_cast<int>(kdep.size()), s.nrowg);
    std::set<std::string> distinct;
    for (const auto& [k, v] : kdep) distinct.insert(v);
    EXPECT_EQ(distinct.size(), kdep.size()) << "a dependent coordinate named twice";

    // Every G row: +1 on a truck or coupler coordinate, -1 on a car coordinate.
    std::map<int, std::vector<std::pair<int, double>>> rows;
    const std::regex term("G\\((\\d+),(\\d+)\\)=([-.0-9]+),");
    for (auto it = std::sregex_iterator(syn.begin(), syn.end(), term); it != std::sregex_iterator(); ++it)
      rows[std::stoi((*it)[1])].push_back({std::stoi((*it)[2]), std::stod((*it)[3])});
    ASSERT_EQ(static_cast<int>(rows.size()), s.nrowg);
    auto component_of = [&](int u) {  // index into names
      int c = 0;
      while (c + 1 < static_cast<int>(first_u.size()) && first_u[static_cast<std::size_t>(c + 1)] <= u) ++c;
      return c;
    };
    std::vector<std::string> name_list;
    for (const auto& [k, name] : names) name_list.push_back(name);
    int coupler_rows = 0;
    for (const auto& [r, t] : rows) {
      ASSERT_EQ(t.size(), 2u) << "row " << r;
      EXPECT_EQ(t[0].second, 1.0);
      EXPECT_EQ(t[1].second, -1.0);
      const int cu = component_of(t[1].first), du = component_of(t[0].first);
      EXPECT_EQ(name_list[static_cast<std::size_t>(cu)], "1.") << "row " << r << " must end on a car";
      const int car_local = t[1].first - first_u[static_cast<std::size_t>(cu)] + 1;
      if (name_list[static_cast<std::size_t>(du)] == "3.") {
        ++coupler_rows;
        // Coupler u1 -> the car before it, rear end (car u3); u2 -> the car after it, front end (car u1).
        const int local = t[0].first - first_u[static_cast<std::size_t>(du)] + 1;
        EXPECT_EQ(car_local, local == 1 ? 3 : 1) << "row " << r;
        EXPECT_EQ(cu, local == 1 ? du - 2 : du + 2) << "row " << r;
      } else {
        EXPECT_EQ(name_list[static_cast<std::size_t>(du)], "2.");
        EXPECT_GE(car_local, 4);  // attachment nodes 4 (front) and 5 (rear): car u4..u7
      }
    }
    EXPECT_EQ(coupler_rows, 2 * (cars - 1));
  }
}

TEST(TrainDeck, WheelsetCardsLagAlongTheTrain) {
  TrainDeckOptions o;
  o.cars = 12;
  o.car_length = 110;
  const TrainSizes s = train_sizes(o);
  const std::string deck = train_deck(o);
  const std::string shake = group_text(deck, "SHAKE");
  EXPECT_EQ(scalar_value(shake, "NAXLE"), s.naxle);
  EXPECT_EQ(scalar_value(shake, "NWHEEL"), s.naxle);
  EXPECT_EQ(scalar_value(shake, "NLOOK"), 30);  // 3 per car, capped at max_look
  EXPECT_EQ(scalar_value(shake, "NFREQ"), 150);
  const auto laxle = list_values(shake, "LAXLE");
  ASSERT_EQ(static_cast<int>(laxle.size()), s.naxle);
  // The cards after SHAKE (I5,6F10.0): coordinate, SP1's wheelset, distance from the first axle.
  const auto lines = lines_of(deck);
  std::size_t first = 0;
  while (first < lines.size() && lines[first].rfind(" $SHAKE", 0) != 0) ++first;
  while (first < lines.size() && lines[first].find("$END") == std::string::npos) ++first;
  ++first;
  const double in_car[] = {0, 8, 83, 91};
  for (int a = 0; a < s.naxle; ++a) {
    ASSERT_LT(first + static_cast<std::size_t>(a), lines.size());
    const std::string& card = lines[first + static_cast<std::size_t>(a)];
    ASSERT_EQ(card.size(), 65u) << card;
    EXPECT_EQ(std::stoi(card.substr(0, 5)), std::stoi(laxle.at(a + 1)));
    EXPECT_EQ(card.substr(5, 50), "       5.01.33333333      .025   3.0E+06   4.5E+02");
    EXPECT_DOUBLE_EQ(std::stod(card.substr(55, 10)), 110.0 * (a / 4) + in_car[a % 4]) << card;
  }
  EXPECT_EQ(lines[first + static_cast<std::size_t>(s.naxle)], " $START NTYPE=5,$END");
}

TEST(TrainDeck, CouplerMatricesFollowTheOptions) {
  TrainDeckOptions o;
  o.cars = 2;
  o.coupler_stiffness = 2.5e5;
  o.coupler_damping = 0;
  const std::string deck = train_deck(o);
  std::string compo;
  for (const auto& card : logical_cards(deck))
    if (card.find("COMNAM=3.00") != std::string::npos) compo = card;
  ASSERT_FALSE(compo.empty());
  EXPECT_NE(compo.find("NU=2,NCON=2,NFREE=0"), std::string::npos);
  EXPECT_NE(compo.find("STIFF(1,1)=250000.,-250000.,STIFF(1,2)=-250000.,250000.,"), std::string::npos);
  EXPECT_NE(compo.find("DAMP(1,1)=0.,0.,DAMP(1,2)=0.,0.,"), std::string::npos);
  EXPECT_EQ(compo.find("AMASS"), std::string::npos);  // massless: NFREE=0 needs no eigen solve
  // One coupler definition on the C.D.F. however many cars; none for a single car.
  o.cars = 9;
  EXPECT_EQ(train_deck(o).find("COMNAM=3.00"), train_deck(o).rfind("COMNAM=3.00"));
  o.cars = 1;
  EXPECT_EQ(train_deck(o).find("COMNAM=3.00"), std::string::npos);
}

TEST(TrainDeck, OptionalBlocksFollowTheOptions) {
  TrainDeckOptions o;
  o.cars = 2;
  o.periodic = false;
  o.nfreq = 37;
  o.look_per_car = 2;
  const std::string shake = group_text(train_deck(o), "SHAKE");
  EXPECT_EQ(shake.find("NFOUR"), std::string::npos);
  EXPECT_EQ(shake.find("NPLOT"), std::string::npos);
  EXPECT_EQ(scalar_value(shake, "NFREQ"), 37);
  const auto look = list_values(shake, "LOOK");
  ASSERT_EQ(look.size(), 4u);
  EXPECT_EQ(look.at(1), "10");
  EXPECT_EQ(look.at(2), "11");
  EXPECT_EQ(look.at(3), "35");  // second car's centre, 25 coordinates on
  EXPECT_EQ(look.at(4), "36");
}

TEST(TrainDeck, InvalidOptionsThrow) {
  auto bad = [](auto change) {
    TrainDeckOptions o;
    change(o);
    EXPECT_THROW((void)train_deck(o), std::invalid_argument);
    EXPECT_THROW((void)train_sizes(o), std::invalid_argument);
  };
  bad([](TrainDeckOptions& o) { o.cars = 0; });
  bad([](TrainDeckOptions& o) { o.cars = -3; });
  bad([](TrainDeckOptions& o) { o.coupler_stiffness = -1; });
  bad([](TrainDeckOptions& o) { o.coupler_stiffness = std::nan(""); });
  bad([](TrainDeckOptions& o) { o.coupler_damping = INFINITY; });
  bad([](TrainDeckOptions& o) { o.car_length = 50; });
  bad([](TrainDeckOptions& o) { o.nfreq = 0; });
  bad([](TrainDeckOptions& o) { o.omin = 0; });
  bad([](TrainDeckOptions& o) { o.omax = o.omin; });
  bad([](TrainDeckOptions& o) { o.look_per_car = 4; });
  bad([](TrainDeckOptions& o) { o.look_per_car = 0; });
  bad([](TrainDeckOptions& o) { o.max_look = 0; });
  try {
    TrainDeckOptions o;
    o.cars = 0;
    (void)train_deck(o);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cars"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dynalist::deckgen
