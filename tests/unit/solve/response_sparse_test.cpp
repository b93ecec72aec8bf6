// Segment 4 on a sparse-path M.D.F. (assembled system, no modes): the direct method is chosen
// automatically and gives the untruncated modal superposition's numbers for every response type.
#include <gtest/gtest.h>

#include "dynalist/core/progress.hpp"
#include "dynalist/solve/response.hpp"
#include "dynalist/solve/synthesis.hpp"
#include "sp1_models.hpp"

namespace dynalist::solve {
namespace {

using namespace sp1;

struct Sp1Both {
  std::vector<ComponentData> cdf = {without_modes(carbody()), without_modes(truck(8))};
  ModalData modal = solve_system(synthesize(cdf, sp1_syn())).modal;
  ModalData sparse = [this] {
    ModalData md = assemble_sparse(cdf, sp1_syn());
    md.u_vectors = CMat(md.nu, 0);
    md.force_projection = CMat(0, md.nu);
    return md;
  }();
};

ResponseRequest every_type() {
  ResponseRequest rq;
  rq.forces.u = {3, 7, 18};  // wheelset lateral coordinates
  rq.forces.forc0 = Vec::Constant(3, 1e4);
  rq.forces.forc1 = Vec::Constant(3, 10.0);
  rq.forces.forc2 = Vec::Zero(3);
  rq.forces.phas0 = Vec::Zero(3);
  rq.forces.phas1 = Vec::LinSpaced(3, 0.0, 0.02);  // lags along the vehicle
  rq.look = {9, 0, 15};
  rq.omin = 0.1;
  rq.omax = 50;
  rq.nfreq = 40;
  rq.psd = true;
  rq.cycles = Vec::LinSpaced(2, 0.1, 50);
  rq.amplitude = Vec::Constant(2, 1e-3);
  rq.nfour = 6;
  rq.period = 0.2;
  rq.a0_over_2 = 0.5;
  rq.a = Vec::LinSpaced(6, 1.0, 0.2);
  rq.b = Vec::LinSpaced(6, -0.5, 0.5);
  return rq;
}

double rel(const Vec& a, const Vec& b) { return (a - b).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff(); }

TEST(SparseMdfResponse, DirectIsChosenAndEqualsModalForEveryResponseType) {
  const Sp1Both s;
  EXPECT_FALSE(holds_assembled_only(s.modal));
  EXPECT_TRUE(holds_assembled_only(s.sparse));
  EXPECT_EQ(effective_method(s.sparse, ResponseMethod::modal), ResponseMethod::direct);
  EXPECT_EQ(effective_method(s.modal, ResponseMethod::modal), ResponseMethod::modal);
  for (int kind : {0, 1, 2}) {
    ResponseRequest rq = every_type();
    rq.kind = kind;
    const ResponseResult m = compute_response(s.modal, rq);
    const ResponseResult d = compute_response(s.sparse, rq);  // method modal requested
    ASSERT_EQ(d.frequency.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const CVec& a = m.frequency[i].response;
      const CVec& b = d.frequency[i].response;
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff()) << "kind " << kind;
      EXPECT_LT(rel(m.psd[i].response, d.psd[i].response), 1e-9);
      EXPECT_NEAR(m.psd[i].rms, d.psd[i].rms, 1e-9 * m.psd[i].rms);
      EXPECT_LT(rel(m.periodic[i].value, d.periodic[i].value), 1e-9);
      EXPECT_NEAR(m.periodic[i].series.a0_over_2, d.periodic[i].series.a0_over_2,
                  1e-9 * std::abs(m.periodic[i].series.a0_over_2) + 1e-300);
    }
    EXPECT_TRUE(d.warnings.empty());
  }
  // The static (W = 0) term of the periodic input is there: A0/2 H(0) with H(0) = (beta^T K beta)^-1 ...
  const ResponseResult d = compute_response(s.sparse, every_type());
  EXPECT_NE(d.periodic[0].series.a0_over_2, 0.0);
}

TEST(SparseMdfResponse, SineAmplitudeMatchesModal) {
  const Sp1Both s;
  ResponseRequest rq = every_type();
  rq.psd = false;
  rq.sine = true;
  const ResponseResult m = compute_response(s.modal, rq), d = compute_response(s.sparse, rq);
  ASSERT_EQ(d.sine.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(rel(m.sine[i].response, d.sine[i].response), 1e-9);
}

}  // namespace
}  // namespace dynalist::solve

namespace dynalist::solve {
namespace {

// The frequencies and harmonics spread over workers, each solving whole frequencies with a
// LookResponse of its own: the same bits as one thread, by the modal and the direct method.
TEST(ResponseThreads, AnyThreadCountGivesTheSameBits) {
  const Sp1Both s;
  for (const ModalData* mdf : {&s.modal, &s.sparse})
    for (ResponseMethod method : {ResponseMethod::modal, ResponseMethod::direct}) {
      ResponseRequest rq = every_type();
      rq.method = method;
      const ResponseResult one = compute_response(*mdf, rq, core::no_progress(), 1);
      for (int threads : {2, 3, 8}) {
        const ResponseResult many = compute_response(*mdf, rq, core::no_progress(), threads);
        ASSERT_EQ(many.frequency.size(), one.frequency.size());
        for (std::size_t i = 0; i < one.frequency.size(); ++i)
          EXPECT_TRUE(many.frequency[i].response == one.frequency[i].response) << "threads " << threads << " look " << i;
        ASSERT_EQ(many.periodic.size(), one.periodic.size());
        for (std::size_t i = 0; i < one.periodic.size(); ++i) {
          EXPECT_TRUE(many.periodic[i].series.a == one.periodic[i].series.a) << "threads " << threads;
          EXPECT_TRUE(many.periodic[i].series.b == one.periodic[i].series.b) << "threads " << threads;
          EXPECT_TRUE(many.periodic[i].value == one.periodic[i].value) << "threads " << threads;
        }
        ASSERT_EQ(many.psd.size(), one.psd.size());
        for (std::size_t i = 0; i < one.psd.size(); ++i) EXPECT_EQ(many.psd[i].rms, one.psd[i].rms);
      }
    }
}

}  // namespace
}  // namespace dynalist::solve
