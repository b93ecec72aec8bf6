// The variable table: Section 3.2's directory, types, defaults, and the generated docs.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "dynalist/deck/variables.hpp"

namespace dynalist::deck {
namespace {

TEST(Variables, Section32DirectoryCounts) {
  // Section 3.3: "The following twelve parameters are input in namelist block START."
  std::map<std::string_view, int> count;
  for (const VarSpec& v : variable_table()) ++count[v.group];
  EXPECT_EQ(count["START"], 12);
  EXPECT_EQ(count["COMPO"], 13);
  EXPECT_EQ(count["UPDATE"], 4);
  EXPECT_EQ(count["EDITT"], 3);
  EXPECT_EQ(count["SYN"], 5);
  EXPECT_EQ(count["SHAKE"], 29);
}

TEST(Variables, ImplicitTypingWithTheManualsExceptions) {
  for (const VarSpec& v : variable_table()) {
    const char c = v.name[0];
    const bool implicit_integer = c >= 'I' && c <= 'N';
    EXPECT_EQ(v.type == VarType::integer, implicit_integer) << v.group << " " << v.name;
  }
  ASSERT_NE(find_variable("COMPO", "COMNAM"), nullptr);
  EXPECT_EQ(find_variable("COMPO", "COMNAM")->type, VarType::real);
  EXPECT_EQ(find_variable("SYN", "PRENAM")->type, VarType::real);
  EXPECT_EQ(find_variable("EDITT", "DELETE")->type, VarType::real);
  EXPECT_EQ(find_variable("SHAKE", "KONVS")->type, VarType::integer);
}

TEST(Variables, DefaultsAndDimensions) {
  EXPECT_EQ(find_variable("START", "SIZE")->default_value, 11.0);
  EXPECT_EQ(find_variable("SHAKE", "KONVS")->default_value, 1.0);
  int nonzero = 0;
  for (const VarSpec& v : variable_table()) nonzero += v.default_value != 0.0;
  EXPECT_EQ(nonzero, 2);
  const VarSpec* amass = find_variable("COMPO", "AMASS");
  ASSERT_EQ(amass->dims.size(), 2u);
  EXPECT_EQ(amass->dims[0].declared, 25);
  EXPECT_EQ(amass->dims[0].follows, "NCON+NFREE");
  EXPECT_EQ(find_variable("UPDATE", "PHI")->dims[0].follows, "NU");
  EXPECT_EQ(find_variable("SYN", "G")->dims[1].declared, 100);
  EXPECT_EQ(find_variable("SYN", "G")->dims[0].follows, "NROWG");
  EXPECT_EQ(find_variable("EDITT", "MODES")->dims[0].follows, "");
  EXPECT_EQ(find_variable("EDITT", "MODES")->dims[0].follows_max, "NMODE2");
  EXPECT_EQ(find_variable("START", "FREQSC")->dims[0].follows, "");
  EXPECT_EQ(find_variable("SHAKE", "AMP")->dims[0].declared, 50);
  EXPECT_EQ(find_variable("SHAKE", "FORC0")->dims[0].declared, 100);
  EXPECT_NE(find_variable("SHAKE", "PHAS0"), nullptr);
  EXPECT_EQ(find_variable("SHAKE", "FORCS"), nullptr);  // OCR spelling is not a variable
  EXPECT_EQ(find_variable("START", "AMASS"), nullptr);
}

TEST(Variables, CommittedDocsEqualTheGeneratedReference) {
  std::ifstream f(std::string(DYNALIST_SOURCE_DIR) + "/docs/namelists.md");
  ASSERT_TRUE(f) << "docs/namelists.md missing";
  std::ostringstream s;
  s << f.rdbuf();
  EXPECT_EQ(s.str(), namelist_reference_markdown())
      << "regenerate docs/namelists.md from namelist_reference_markdown()";
}

}  // namespace
}  // namespace dynalist::deck
