// Segment 4: frequency, PSD, sine and periodic response at the LOOK
// coordinates, by modal superposition (with the static correction for truncated
// mode sets) or by the direct sparse solve of the assembled system
// (docs/theory.md, "M.D.F. contents and Segment 4").
#include "dynalist/solve/response.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <utility>

#include "dynalist/core/error.hpp"
#include "dynalist/core/parallel.hpp"
#include "dynalist/solve/sparse_direct.hpp"
#include "dynalist/solve/synthesis.hpp"

namespace dynalist::solve {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
const std::string kSubject = "system";

cplx kind_factor(double omega, int kind) {
  cplx f(1, 0);
  for (int k = 0; k < kind; ++k) f *= cplx(0, omega);
  return f;
}

// Whether b is upper quasi-triangular: zero below its first subdiagonal, with no two adjacent
// subdiagonal entries (the diagonal blocks are 1 x 1 or 2 x 2). A block from a Schur form is.
bool quasi_triangular(const CMat& b) {
  const Eigen::Index m = b.rows();
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = j + 2; i < m; ++i)
      if (b(i, j) != cplx(0, 0)) return false;
  for (Eigen::Index j = 0; j + 2 < m; ++j)
    if (b(j + 1, j) != cplx(0, 0) && b(j + 2, j + 1) != cplx(0, 0)) return false;
  return true;
}

// x <- (s I - b)^-1 x for an upper quasi-triangular b: back substitution by columns, O(m^2) where
// an LU factorisation at every frequency is O(m^3); a 2 x 2 diagonal block is solved with
// partial pivoting.
void quasi_triangular_solve(const CMat& b, cplx s, CVec& x) {
  Eigen::Index j = b.rows() - 1;
  while (j >= 0) {
    if (j > 0 && b(j, j - 1) != cplx(0, 0)) {
      // [a11 a12; a21 a22] [x(j-1); x(j)] = [x(j-1); x(j)], a = s I - b on rows and columns j-1, j.
      cplx a11 = s - b(j - 1, j - 1), a12 = -b(j - 1, j), a21 = -b(j, j - 1), a22 = s - b(j, j);
      cplx r1 = x(j - 1), r2 = x(j);
      if (std::abs(a21) > std::abs(a11)) {
        std::swap(a11, a21);
        std::swap(a12, a22);
        std::swap(r1, r2);
      }
      const cplx l = a21 / a11;
      const cplx second = (r2 - l * r1) / (a22 - l * a12);
      const cplx first = (r1 - a12 * second) / a11;
      x(j - 1) = first;
      x(j) = second;
      x.head(j - 1).noalias() += b.col(j - 1).head(j - 1) * first + b.col(j).head(j - 1) * second;
      j -= 2;
    } else {
      x(j) /= s - b(j, j);
      x.head(j).noalias() += b.col(j).head(j) * x(j);
      j -= 1;
    }
  }
}

// The given rows of a sparse matrix, in that order, as a sparse matrix (O(nnz),
// no dense copy).
SpMat rows_of(const SpMat& a, const std::vector<int>& rows) {
  const Eigen::SparseMatrix<double, Eigen::RowMajor> by_rows = a;
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(by_rows, rows[i]); it; ++it)
      t.emplace_back(static_cast<int>(i), static_cast<int>(it.col()), it.value());
  SpMat out(static_cast<Eigen::Index>(rows.size()), a.cols());
  out.setFromTriplets(t.begin(), t.end());
  out.makeCompressed();
  return out;
}

// Positions of s's entries in the value array of `pattern` (same size, s's
// pattern a subset of it, both compressed): a column-by-column merge of sorted
// row indices.
std::vector<Eigen::Index> scatter_map(const SpMat& s, const CSpMat& pattern) {
  std::vector<Eigen::Index> map;
  map.reserve(static_cast<std::size_t>(s.nonZeros()));
  for (Eigen::Index j = 0; j < s.outerSize(); ++j) {
    Eigen::Index p = pattern.outerIndexPtr()[j];
    const Eigen::Index end = pattern.outerIndexPtr()[j + 1];
    for (Eigen::Index k = s.outerIndexPtr()[j]; k < s.outerIndexPtr()[j + 1]; ++k) {
      while (p < end && pattern.innerIndexPtr()[p] < s.innerIndexPtr()[k]) ++p;
      if (p == end || pattern.innerIndexPtr()[p] != s.innerIndexPtr()[k])
        throw NumericalError(kSubject, "the direct method's matrix pattern does not hold K, C and M");
      map.push_back(p);
    }
  }
  return map;
}

// The request stage (request::shake_request) has checked all of this against the deck; a request
// that still fails is a caller's mistake, reported against the system like any numerical failure.
void check_request(const ModalData& mdf, const ResponseRequest& rq) {
  auto bad = [](const std::string& m) { throw NumericalError(kSubject, "invalid response request: " + m); };
  const auto nax = rq.forces.u.size();
  for (int u : rq.forces.u)
    if (u < 0 || u >= mdf.nu)
      bad("force coordinate u" + std::to_string(u + 1) + " outside 1.." + std::to_string(mdf.nu));
  for (int u : rq.look)
    if (u < 0 || u >= mdf.nu)
      bad("response coordinate u" + std::to_string(u + 1) + " outside 1.." + std::to_string(mdf.nu));
  for (const Vec* v : {&rq.forces.forc0, &rq.forces.forc1, &rq.forces.forc2, &rq.forces.phas0, &rq.forces.phas1})
    if (v->size() != 0 && static_cast<std::size_t>(v->size()) != nax) bad("force coefficients do not match LAXLE");
  if (rq.kind < 0 || rq.kind > 2) bad("KIND must be 0, 1 or 2");
  if (rq.nfreq > 0 && (!(rq.omin > 0) || !(rq.omax > rq.omin))) bad("frequency range needs 0 < OMIN < OMAX");
  if ((rq.psd || rq.sine) && rq.nfreq <= 0) bad("PSD or sine response needs NFREQ > 0");
  if (rq.nfour > 0 && !(rq.period > 0)) bad("periodic response needs PERIOD > 0");
}

// Evaluates U(iW) at the LOOK rows for the request's force distribution, KIND
// included.
class LookResponse {
 public:
  LookResponse(const ModalData& mdf, const ResponseRequest& rq, ResponseResult& result)
      : mdf_(mdf), rq_(rq), direct_(effective_method(mdf, rq.method) == ResponseMethod::direct) {
    const auto nc = mdf.eigenvalues.size();
    if (mdf.u_vectors.rows() != mdf.nu || mdf.u_vectors.cols() != nc || mdf.force_projection.rows() != nc ||
        mdf.force_projection.cols() != mdf.nu)
      throw NumericalError(kSubject, "modal data sizes are inconsistent (NUNCOT, NCOLT)");
    const auto nl = static_cast<Eigen::Index>(rq.look.size());
    const auto na = static_cast<Eigen::Index>(rq.forces.u.size());
    if (direct_) {
      setup_direct();
      return;
    }
    psi_look_.resize(nl, nc);
    for (Eigen::Index i = 0; i < nl; ++i) psi_look_.row(i) = mdf.u_vectors.row(rq.look[i]);
    p_axle_.resize(nc, na);
    for (Eigen::Index j = 0; j < na; ++j) p_axle_.col(j) = mdf.force_projection.col(rq.forces.u[j]);
    setup_blocks(nc);
    if (mdf.truncated && rq.static_correction) setup_static_correction(result);
  }

  CVec at(double omega) {
    const CVec f = force_vector(rq_.forces, omega);
    CVec u;
    if (direct_) {
      fill_values(omega);  // same pattern at every frequency: symbolic analysis
                           // is re-used
      lu_.factor(dynamic_);
      const CVec q = lu_.solve(rhs_c_ * f);
      u = out_c_ * q;
    } else {
      CVec r = p_axle_ * f;
      apply_modal_inverse(r, cplx(0, omega));
      u = psi_look_ * r;
      if (correction_.size() > 0) u += correction_ * f;
    }
    return u * kind_factor(omega, rq_.kind);
  }

  bool corrected() const { return correction_.size() > 0; }
  // W = 0 can be evaluated (no rigid-body mode / non-singular stiffness).
  bool static_defined() const {
    if (direct_) return true;  // the factorisation decides
    const double scale = mdf_.eigenvalues.size() ? mdf_.eigenvalues.cwiseAbs().maxCoeff() : 0.0;
    for (Eigen::Index k = 0; k < mdf_.eigenvalues.size(); ++k)
      if (std::abs(mdf_.eigenvalues(k)) <= 1e-12 * scale) return false;
    return true;
  }

 private:
  void require_assembled(const char* what) const {
    if (mdf_.phi.rows() != mdf_.nu || mdf_.beta.rows() != mdf_.phi.cols() ||
        mdf_.stiffness.rows() != mdf_.beta.rows() || mdf_.stiffness.cols() != mdf_.beta.rows() || mdf_.beta.rows() == 0)
      throw NumericalError(kSubject, std::string(what) + " needs the assembled PHI, beta and K on the M.D.F.");
  }

  // beta^T phi^T restricted to the LAXLE columns, and (phi beta) restricted to
  // the LOOK rows: sparse, so a frequency costs O(nnz) beyond the
  // factorisation.
  void setup_projections() {
    const SpMat phib = (mdf_.phi * mdf_.beta).pruned();
    out_ = rows_of(phib, rq_.look);
    rhs_ = SpMat(rows_of(phib, rq_.forces.u).transpose());  // NINDEP x NAXLE
  }

  void setup_direct() {
    require_assembled("the direct method");
    if (mdf_.mass.rows() != mdf_.stiffness.rows() || mdf_.damping.rows() != mdf_.stiffness.rows())
      throw NumericalError(kSubject, "the direct method needs the assembled M, C and K on the M.D.F.");
    setup_projections();
    out_c_ = out_.cast<cplx>();
    rhs_c_ = rhs_.cast<cplx>();
    const ReducedSystem r = reduce(mdf_);
    k_red_ = r.stiffness;
    c_red_ = r.damping;
    m_red_ = r.mass;
    // One pattern for every frequency: the union of K, C and M; each term's
    // values are scattered into it through a precomputed map.
    SpMat ones_k = k_red_, ones_c = c_red_, ones_m = m_red_;
    for (SpMat* x : {&ones_k, &ones_c, &ones_m}) x->coeffs().setOnes();
    SpMat uni = (ones_k + ones_c + ones_m).eval();
    uni.makeCompressed();
    dynamic_ = uni.cast<cplx>();
    dynamic_.makeCompressed();
    k_map_ = scatter_map(k_red_, dynamic_);
    c_map_ = scatter_map(c_red_, dynamic_);
    m_map_ = scatter_map(m_red_, dynamic_);
    lu_.analyze(dynamic_);
  }

  void fill_values(double omega) {
    cplx* v = dynamic_.valuePtr();
    std::fill(v, v + dynamic_.nonZeros(), cplx(0, 0));
    auto add = [v](const SpMat& x, const std::vector<Eigen::Index>& map, cplx w) {
      const double* xv = x.valuePtr();
      for (std::size_t k = 0; k < map.size(); ++k) v[map[k]] += w * xv[k];
    };
    add(k_red_, k_map_, 1.0);
    add(c_red_, c_map_, cplx(0, omega));
    add(m_red_, m_map_, -omega * omega);
  }

  void setup_static_correction(ResponseResult& result) {
    try {
      require_assembled("the static correction");
    } catch (const NumericalError& e) {
      result.warnings.push_back(std::string(e.what()) + "; static correction not applied");
      return;
    }
    if (!static_defined()) {
      result.warnings.push_back(
          "a retained mode has eigenvalue 0 (rigid-body "
          "motion); static correction not applied");
      return;
    }
    setup_projections();
    const SpMat bt = mdf_.beta.transpose();
    SpMat kr = (bt * mdf_.stiffness * mdf_.beta).eval();
    kr.makeCompressed();
    RealSparseLu lu("system static stiffness");
    try {
      lu.factor(kr);
    } catch (const NumericalError& e) {
      result.warnings.push_back(std::string("beta^T K beta is singular (") + e.what() +
                                "); static correction not applied");
      return;
    }
    const Mat g = out_ * lu.solve(Mat(rhs_));  // NLOOK x NAXLE
    CMat p0 = p_axle_;
    for (Eigen::Index j = 0; j < p0.cols(); ++j) {
      CVec col = p0.col(j);
      apply_modal_inverse(col, cplx(0, 0));
      p0.col(j) = col;
    }
    correction_ = g.cast<cplx>() - psi_look_ * p0;
  }

  // A near-defective block's modes take the block's basis columns and
  // projection rows; the rest keep their own (docs/theory.md "Near-defective
  // clusters").
  void setup_blocks(Eigen::Index nc) {
    in_block_.assign(static_cast<std::size_t>(nc), 0);
    for (const ModalBlock& b : mdf_.blocks) {
      block_quasi_triangular_.push_back(quasi_triangular(b.matrix) ? 1 : 0);
      for (std::size_t j = 0; j < b.modes.size(); ++j) {
        const int k = b.modes[j];
        if (k < 0 || k >= nc || in_block_[static_cast<std::size_t>(k)])
          throw NumericalError(
              kSubject, "a near-defective block names mode " + std::to_string(k + 1) + " twice or outside the modes");
        in_block_[static_cast<std::size_t>(k)] = 1;
        const auto jj = static_cast<Eigen::Index>(j);
        for (std::size_t i = 0; i < rq_.look.size(); ++i)
          psi_look_(static_cast<Eigen::Index>(i), k) = b.u_basis(rq_.look[i], jj);
        for (std::size_t a = 0; a < rq_.forces.u.size(); ++a)
          p_axle_(k, static_cast<Eigen::Index>(a)) = b.projection(jj, rq_.forces.u[a]);
      }
    }
  }

  // r <- (s I - Lambda)^-1 r, with (s I - B)^-1 on each block's modes.
  void apply_modal_inverse(CVec& r, cplx s) const {
    for (Eigen::Index k = 0; k < r.size(); ++k)
      if (!in_block_[static_cast<std::size_t>(k)]) r(k) /= (s - mdf_.eigenvalues(k));
    for (std::size_t k = 0; k < mdf_.blocks.size(); ++k) {
      const ModalBlock& b = mdf_.blocks[k];
      const auto m = static_cast<Eigen::Index>(b.modes.size());
      CVec x(m);
      for (Eigen::Index j = 0; j < m; ++j) x(j) = r(b.modes[static_cast<std::size_t>(j)]);
      if (block_quasi_triangular_[k]) {
        quasi_triangular_solve(b.matrix, s, x);
      } else {
        const CMat a = s * CMat::Identity(m, m) - b.matrix;
        x = a.partialPivLu().solve(x);
      }
      for (Eigen::Index j = 0; j < m; ++j) r(b.modes[static_cast<std::size_t>(j)]) = x(j);
    }
  }

  const ModalData& mdf_;
  const ResponseRequest& rq_;
  bool direct_ = false;
  std::vector<char> in_block_;                // per mode: its term is part of a block
  std::vector<char> block_quasi_triangular_;  // per block: solved by back substitution
  CMat psi_look_, p_axle_, correction_;
  SpMat out_, rhs_;
  CSpMat out_c_, rhs_c_;
  SpMat k_red_, c_red_, m_red_;
  CSpMat dynamic_;  // K + iW C - W^2 M on the union pattern, refilled per frequency
  std::vector<Eigen::Index> k_map_, c_map_, m_map_;
  ComplexSparseLu lu_{kSubject};
};

// The response at every omega (one column each) on up to `threads` workers. A direct solve
// factors into its LookResponse's own members, so each worker borrows a LookResponse of its own
// (`first`, then copies built like it); every frequency is computed whole by one worker, so the
// columns are the same bits for any thread count. Reports each finished frequency as `what`.
CMat responses_at(const std::vector<double>& omegas, LookResponse& first, const ModalData& mdf, const ResponseRequest& rq,
                  int threads, core::Progress& progress, const char* what) {
  CMat u(static_cast<Eigen::Index>(rq.look.size()), static_cast<Eigen::Index>(omegas.size()));
  std::mutex pool_mutex;
  std::vector<LookResponse*> idle{&first};
  std::vector<std::unique_ptr<LookResponse>> spares;
  std::atomic<long> done{0};
  const auto total = static_cast<long>(omegas.size());
  core::parallel_for(omegas.size(), threads, [&](std::size_t k) {
    LookResponse* look = nullptr;
    {
      std::lock_guard<std::mutex> lock(pool_mutex);
      if (!idle.empty()) {
        look = idle.back();
        idle.pop_back();
      }
    }
    if (!look) {
      ResponseResult notes;  // a copy's warnings repeat the first one's
      auto fresh = std::make_unique<LookResponse>(mdf, rq, notes);
      std::lock_guard<std::mutex> lock(pool_mutex);
      spares.push_back(std::move(fresh));
      look = spares.back().get();
    }
    struct GiveBack {
      std::mutex& m;
      std::vector<LookResponse*>& idle;
      LookResponse* look;
      ~GiveBack() {
        std::lock_guard<std::mutex> lock(m);
        idle.push_back(look);
      }
    } give_back{pool_mutex, idle, look};
    u.col(static_cast<Eigen::Index>(k)) = look->at(omegas[k]);
    progress.step(what, ++done, total);
  });
  return u;
}

}  // namespace

Vec frequency_grid(double omin, double omax, int nfreq) {
  if (nfreq <= 0) return Vec::Constant(1, omin);
  Vec f(nfreq + 1);
  const double ratio = omax / omin;
  for (int k = 0; k <= nfreq; ++k) f(k) = omin * std::pow(ratio, static_cast<double>(k) / nfreq);
  f(nfreq) = omax;  // exact end point
  return f;
}

double wheelset_force(double gauge, double radius, double cone_angle, double creep) {
  return 2.0 * creep * cone_angle * (0.5 * gauge) / radius;
}

CVec force_vector(const ForceDistribution& fd, double omega) {
  const auto n = static_cast<Eigen::Index>(fd.u.size());
  auto at = [](const Vec& v, Eigen::Index j) { return v.size() > j ? v(j) : 0.0; };
  const cplx iw(0, omega);
  CVec f(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const cplx amp = at(fd.forc0, j) + iw * at(fd.forc1, j) + iw * iw * at(fd.forc2, j);
    f(j) = amp * std::exp(cplx(0, -(kTwoPi * at(fd.phas0, j) + omega * at(fd.phas1, j))));
  }
  return f;
}

double phase_lag_degrees(cplx value) {
  double lag = -std::arg(value) * 180.0 / std::numbers::pi;
  if (lag <= -180.0) lag += 360.0;
  if (lag > 180.0) lag -= 360.0;
  return lag;
}

bool holds_assembled_only(const ModalData& mdf) {
  return mdf.eigenvalues.size() == 0 && mdf.beta.rows() > 0 && mdf.phi.rows() == mdf.nu;
}

ResponseMethod effective_method(const ModalData& mdf, ResponseMethod requested) {
  return holds_assembled_only(mdf) ? ResponseMethod::direct : requested;
}

ResponseResult compute_response(const ModalData& mdf, const ResponseRequest& rq, core::Progress& progress, int threads) {
  check_request(mdf, rq);
  ResponseResult result;
  LookResponse look(mdf, rq, result);
  result.static_correction_applied = look.corrected();
  const auto nl = rq.look.size();

  if (rq.nfreq > 0) {
    const Vec f = frequency_grid(rq.omin, rq.omax, rq.nfreq);
    std::vector<double> omegas(static_cast<std::size_t>(f.size()));
    for (Eigen::Index k = 0; k < f.size(); ++k) omegas[static_cast<std::size_t>(k)] = kTwoPi * f(k);
    const CMat u = responses_at(omegas, look, mdf, rq, threads, progress, "frequency");
    for (std::size_t i = 0; i < nl; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      result.frequency.push_back({rq.look[i], f, u.row(ii).transpose()});
    }
    if (rq.psd || rq.sine) {
      Vec input(f.size());
      for (Eigen::Index k = 0; k < f.size(); ++k) input(k) = loglog_interpolate(rq.cycles, rq.amplitude, f(k));
      const SpectrumStatistics in_stats = spectrum_statistics(f, input, rq.flim);
      for (std::size_t i = 0; i < nl; ++i) {
        const Vec h = u.row(static_cast<Eigen::Index>(i)).transpose().cwiseAbs();
        if (rq.psd) {
          PsdCurve c{rq.look[i], f, input, h.cwiseAbs2().cwiseProduct(input)};
          const SpectrumStatistics st = spectrum_statistics(f, c.response, rq.flim);
          c.rms = st.rms;
          c.median_hz = st.median_hz;
          c.input_rms = in_stats.rms;
          c.input_median_hz = in_stats.median_hz;
          result.psd.push_back(c);
        } else {
          result.sine.push_back({rq.look[i], f, input, h.cwiseProduct(input)});
        }
      }
    }
  }

  if (rq.nfour > 0) {
    FourierSeries input;
    if (rq.wave_time.size() >= 2) {
      input = fourier_of_waveform(rq.wave_time, rq.wave, rq.period, rq.nfour);
    } else {
      input.a0_over_2 = rq.a0_over_2;
      input.a = Vec::Zero(rq.nfour);
      input.b = Vec::Zero(rq.nfour);
      const auto na = std::min<Eigen::Index>(rq.nfour, rq.a.size());
      const auto nb = std::min<Eigen::Index>(rq.nfour, rq.b.size());
      input.a.head(na) = rq.a.head(na);
      input.b.head(nb) = rq.b.head(nb);
    }
    result.input_wave = sample_series(input, rq.period, -1);
    const double w0 = kTwoPi / rq.period;
    CMat h = CMat::Zero(static_cast<Eigen::Index>(nl), rq.nfour + 1);
    // Static term H(0): zero for velocity and acceleration; undefined with a
    // rigid-body mode.
    if (rq.kind == 0 && input.a0_over_2 != 0.0) {
      bool ok = look.static_defined();
      if (ok) {
        try {
          h.col(0) = look.at(0.0);
        } catch (const NumericalError&) {
          ok = false;
        }
      }
      if (!ok)
        result.warnings.push_back(
            "periodic input has a static term (A0/2) but the system has "
            "rigid-body motion (eigenvalue 0 or singular "
            "stiffness): its static response is unbounded and is left out of "
            "the periodic response");
    }
    std::vector<double> harmonics(static_cast<std::size_t>(rq.nfour));
    for (int n = 1; n <= rq.nfour; ++n) harmonics[static_cast<std::size_t>(n - 1)] = n * w0;
    h.rightCols(rq.nfour) = responses_at(harmonics, look, mdf, rq, threads, progress, "harmonic");
    for (std::size_t i = 0; i < nl; ++i)
      result.periodic.push_back(
          sample_series(respond(input, h.row(static_cast<Eigen::Index>(i)).transpose()), rq.period, rq.look[i]));
  }
  return result;
}

namespace {
bool finite(const Vec& v) { return v.allFinite(); }
bool finite(const CVec& v) { return v.allFinite(); }
bool finite(double x) { return std::isfinite(x); }
bool finite(const FourierSeries& s) { return finite(s.a0_over_2) && finite(s.a) && finite(s.b); }
bool finite(const PeriodicCurve& c) {
  return finite(c.series) && finite(c.value) && finite(c.max) && finite(c.min) && finite(c.rms);
}
}  // namespace

void check_finite(const ResponseResult& result, const std::string& subject) {
  auto fail = [&subject](const std::string& quantity, int u) {
    throw NumericalError(subject, "the " + quantity + (u >= 0 ? " at coordinate " + std::to_string(u + 1) : "") + " is not finite");
  };
  for (const FrequencyCurve& c : result.frequency)
    if (!finite(c.response)) fail("frequency response", c.u);
  for (const PsdCurve& c : result.psd) {
    if (!finite(c.input) || !finite(c.input_rms) || !finite(c.input_median_hz)) fail("input PSD", -1);
    if (!finite(c.response) || !finite(c.rms) || !finite(c.median_hz)) fail("PSD response", c.u);
  }
  for (const SineCurve& c : result.sine) {
    if (!finite(c.input)) fail("input sine amplitude", -1);
    if (!finite(c.response)) fail("sine response", c.u);
  }
  if (result.input_wave && !finite(*result.input_wave)) fail("periodic input waveform", -1);
  for (const PeriodicCurve& c : result.periodic)
    if (!finite(c)) fail("periodic response", c.u);
}

}  // namespace dynalist::solve
