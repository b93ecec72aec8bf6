// SYN and EDITT namelists -> solver inputs; every error at its element's card.
#include <gtest/gtest.h>

#include "dynalist/request/edit_request.hpp"
#include "dynalist/request/syn_request.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/deck/deck.hpp"

namespace dynalist::request {
namespace {

// Component `name` with nu u-coordinates, ncon constrained + nfree free p (PHI = identity-like).
solve::ComponentData component(double name, int nu, int ncon, int nfree, int modes = 0) {
  solve::ComponentData d;
  d.model.name = name;
  d.model.nu = nu;
  d.model.ncon = ncon;
  d.model.nfree = nfree;
  const int n = ncon + nfree;
  d.model.mass = d.model.damping = d.model.stiffness = Mat::Identity(n, n);
  d.model.phi = Mat::Identity(nu, n);
  d.modes.eigenvalues = CVec::Zero(modes);
  d.modes.right = d.modes.left = CMat::Zero(2 * nfree, modes);
  d.modes_computed = modes;
  return d;
}

// Sample Problem 1's file: car 1.00 (7 u, 4 constrained), truck 2.00 (8 u, 8 constrained).
std::vector<solve::ComponentData> sp1_cdf() { return {component(1.0, 7, 4, 0), component(2.0, 8, 8, 0)}; }

deck::GroupValues group(const std::string& ntype, const std::string& body) {
  const std::string text = " TEST\n $START NTYPE=" + ntype + ",$END\n" + body + "\n $START NTYPE=5,$END\n";
  Diagnostics diags;
  const deck::Deck d = deck::parse_deck(text, "t.dat", diags);
  EXPECT_GE(d.cases.size(), 1u);
  EXPECT_TRUE(d.cases.at(0).group.has_value());
  return *d.cases.at(0).group;
}

const std::string kSp1Syn =
    " $SYN NCOMP=3,PRENAM(1)=2.,1.,2.,NROWG=4,KDEP(1)=1,2,13,14,\n"
    " G(1,1)=1.,G(1,12)=-1.,G(2,2)=1.,G(2,13)=-1.,\n"
    " G(3,16)=1.,G(3,14)=-1.,G(4,17)=1.,G(4,15)=-1.,$END";

std::string syn_error(const std::string& body, const std::vector<solve::ComponentData>& cdf = sp1_cdf()) {
  try {
    syn_request(group("3", body), cdf);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

TEST(SynRequest, SampleProblem1) {
  const SynRequest r = syn_request(group("3", kSp1Syn), sp1_cdf());
  EXPECT_EQ(r.input.components, (std::vector<int>{1, 0, 1}));
  EXPECT_EQ(r.names, (std::vector<double>{2.0, 1.0, 2.0}));
  EXPECT_EQ(r.input.kdep, (std::vector<int>{0, 1, 12, 13}));
  const Mat g(r.input.g_sparse);  // the reader fills the sparse G only
  EXPECT_EQ(r.input.g.size(), 0);
  ASSERT_EQ(g.rows(), 4);
  ASSERT_EQ(g.cols(), 23);
  EXPECT_EQ(g(0, 11), -1.0);
  EXPECT_EQ(g(3, 16), 1.0);
  EXPECT_EQ(g.cwiseAbs().sum(), 8.0);
  EXPECT_EQ(r.input.g_sparse.nonZeros(), 8);
}

TEST(SynRequest, UnknownNameCitesPrenamElement) {
  EXPECT_EQ(syn_error(" $SYN NCOMP=2,\n PRENAM(1)=1.,3.,NROWG=0,$END"),
            "t.dat:4:15: error: PRENAM(2) = 3.00 is not on the component data file (it holds 1.00 2.00)");
}

TEST(SynRequest, CountsMustMatch) {
  EXPECT_NE(syn_error(" $SYN NCOMP=3,PRENAM(1)=2.,1.,NROWG=0,$END").find("NCOMP = 3 but PRENAM has 2 entries"),
            std::string::npos);
  const std::string k = syn_error(" $SYN NCOMP=1,PRENAM(1)=1.,NROWG=1,\n KDEP(1)=1,2,G(1,1)=1.,$END");
  EXPECT_NE(k.find("KDEP(2) is given but NROWG = 1"), std::string::npos) << k;
  EXPECT_NE(syn_error(" $SYN NCOMP=0,$END").find("NCOMP = 0"), std::string::npos);
}

TEST(SynRequest, GBeyondTheSystemCitesTheElement) {
  EXPECT_EQ(syn_error(" $SYN NCOMP=1,PRENAM(1)=1.,NROWG=1,KDEP(1)=1,\n G(1,1)=1.,\n G(1,8)=1.,$END"),
            "t.dat:5:9: error: G(1,8) is beyond the 7 system u-coordinates (NUNCOT)");
  const std::string g = syn_error(" $SYN NCOMP=1,PRENAM(1)=1.,NROWG=1,KDEP(1)=1,\n G(2,1)=1.,$END");
  EXPECT_NE(g.find("G(2,1) is beyond NROWG = 1"), std::string::npos) << g;
}

TEST(SynRequest, RuleViolationsCiteKdepOrG) {
  // A free coordinate named dependent (truck with 2 constrained + 6 free).
  const std::vector<solve::ComponentData> cdf = {component(1.0, 7, 4, 0), component(2.0, 8, 2, 6)};
  const std::string e = syn_error(
      " $SYN NCOMP=3,PRENAM(1)=2.,1.,2.,NROWG=4,\n KDEP(1)=1,2,13,\n KDEP(4)=15,\n"
      " G(1,1)=1.,G(1,12)=-1.,G(2,2)=1.,G(2,13)=-1.,\n G(3,16)=1.,G(3,14)=-1.,G(4,17)=1.,G(4,15)=-1.,$END",
      cdf);
  EXPECT_NE(e.find("t.dat:5:10: error: KDEP(4) = 15 is free coordinate p3 of component 2.00"), std::string::npos) << e;
  // Duplicate: cites the repeat.
  const std::string d = syn_error(
      " $SYN NCOMP=3,PRENAM(1)=2.,1.,2.,NROWG=4,KDEP(1)=1,2,13,\n KDEP(4)=1,\n"
      " G(1,1)=1.,G(1,12)=-1.,G(2,2)=1.,G(2,13)=-1.,\n G(3,16)=1.,G(3,14)=-1.,G(4,17)=1.,G(4,15)=-1.,$END");
  EXPECT_EQ(d, "t.dat:4:10: error: KDEP(4) = 1 repeats KDEP(1)");
  // Singular (G PHI)_d: row 4 repeats row 3; the error is at row 4's first G card.
  const std::string s = syn_error(
      " $SYN NCOMP=3,PRENAM(1)=2.,1.,2.,NROWG=4,KDEP(1)=1,2,13,14,\n"
      " G(1,1)=1.,G(1,12)=-1.,G(2,2)=1.,G(2,13)=-1.,\n G(3,16)=1.,G(3,14)=-1.,\n G(4,16)=1.,G(4,14)=-1.,$END");
  EXPECT_NE(s.find("t.dat:6:21: error: the dependent p-coordinates 1 2 13 14 cannot be solved from constraint rows 1 2 3 "
                   "4: (G PHI)_d is singular (rank 3 of 4)"),
            std::string::npos)
      << s;
}

// ---- EDITT ----
std::string edit_error(const std::string& body, const std::vector<solve::ComponentData>& cdf) {
  Diagnostics diags;
  try {
    edit_request(group("2", body), cdf, diags);
  } catch (const InputError& e) {
    return e.formatted();
  }
  return "no error";
}

std::vector<solve::ComponentData> sp3_cdf() { return {component(1.0, 7, 4, 0), component(2.0, 8, 2, 6, 12)}; }

TEST(EditRequest, SampleProblem3KeepsEightTruckModes) {
  Diagnostics diags;
  const EditRequest r =
      edit_request(group("2", " $EDITT NMODE2(1)=0,8,MODES(1,2)=1,2,3,4,5,6,7,8,$END"), sp3_cdf(), diags);
  EXPECT_FALSE(r.delete_component);
  ASSERT_EQ(r.keep.size(), 2u);
  EXPECT_TRUE(r.keep[0].empty());
  EXPECT_EQ(r.keep[1], (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(diags.warning_count(), 0u);
}

TEST(EditRequest, DeleteByName) {
  Diagnostics diags;
  const EditRequest r = edit_request(group("2", " $EDITT DELETE=2.00,$END"), sp1_cdf(), diags);
  EXPECT_TRUE(r.delete_component);
  EXPECT_EQ(r.delete_name, 2.0);
  EXPECT_EQ(edit_error(" $EDITT\n DELETE=3.00,$END", sp1_cdf()),
            "t.dat:4:9: error: DELETE = 3.00 names no component on the component data file (it holds 1.00 2.00)");
}

TEST(EditRequest, ErrorsAtNmode2AndModes) {
  EXPECT_EQ(edit_error(" $EDITT NMODE2(1)=0,\n NMODE2(3)=1,$END", sp3_cdf()),
            "t.dat:4:12: error: NMODE2(3) is given but the component data file holds only 2 components");
  EXPECT_NE(edit_error(" $EDITT NMODE2(1)=0,$END", sp3_cdf()).find("NMODE2 has 1 entry but needs one for each of the 2"),
            std::string::npos);
  EXPECT_EQ(edit_error(" $EDITT NMODE2(1)=0,2,\n MODES(1,2)=3,\n MODES(2,2)=13,$END", sp3_cdf()),
            "t.dat:5:13: error: MODES(2,2) = 13 is not a mode of component 2.00 (modes 1 to 12 are on the component "
            "data file)");
  EXPECT_EQ(edit_error(" $EDITT NMODE2(1)=0,\n NMODE2(2)=3,MODES(1,2)=1,2,$END", sp3_cdf()),
            "t.dat:4:12: error: NMODE2(2) = 3 but MODES(3,2) is not given");
  EXPECT_EQ(edit_error(" $EDITT NMODE2(1)=1,0,MODES(1,1)=1,$END", sp3_cdf()),
            "t.dat:3:19: error: NMODE2(1) = 1 but component 1.00 has only 0 modes on the component data file");
  EXPECT_NE(edit_error(" $EDITT $END", sp3_cdf()).find("EDITT gives neither DELETE nor NMODE2"), std::string::npos);
}

}  // namespace
}  // namespace dynalist::request
