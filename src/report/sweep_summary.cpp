// The `dynalist sweep` summary (sweep_summary.hpp).
#include "dynalist/report/sweep_summary.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "dynalist/core/format.hpp"
#include "dynalist/report/fortran_format.hpp"

namespace dynalist::report {
namespace {

std::string g9(double v) { return format_double("%.9g", v); }

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

constexpr std::size_t kPrintedSensitivities = 20;

}  // namespace

std::string velocity_unit(const std::string& length_unit) {
  return (length_unit.empty() ? std::string("length units") : length_unit) + "/s";
}

std::string sensitivity_table(const std::vector<SensitivityRow>& rows) {
  const std::string h_rel = "D RE(LAMBDA)/DP * P", h_par = "PARAMETER", h_val = "VALUE";
  std::vector<std::string> rel, val;
  std::size_t w_rel = h_rel.size(), w_par = h_par.size(), w_val = h_val.size();
  for (const SensitivityRow& r : rows) {
    rel.push_back(g9(r.relative));
    val.push_back(g9(r.value));
    w_rel = std::max(w_rel, rel.back().size());
    w_par = std::max(w_par, r.parameter.size());
    w_val = std::max(w_val, val.back().size());
  }
  auto line = [&](const std::string& a, const std::string& b, const std::string& c) {
    std::string s = "   " + pad_left(a, w_rel) + "   " + pad_right(b, w_par) + "   " + pad_left(c, w_val);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s + '\n';
  };
  std::string out = line(h_rel, h_par, h_val);
  for (std::size_t k = 0; k < rows.size(); ++k) out += line(rel[k], rows[k].parameter, val[k]);
  return out;
}

std::string system_method_line(const SweepSummary& s) {
  return s.sparse ? "SYSTEM METHOD SPARSE: THE " + std::to_string(s.modes) + " LEAST-DAMPED MODES AT EACH SPEED"
                  : "SYSTEM METHOD DENSE: EVERY SYSTEM MODE AT EACH SPEED";
}

std::string sweep_summary(const SweepSummary& s) {
  const std::string unit = " " + upper(s.velocity_unit);
  std::string out = " DYNALIST SWEEP  " + s.title + '\n';
  out += " VELOCITY " + g9(s.from) + " TO " + g9(s.to) + unit + " IN " + std::to_string(s.steps) + " STEPS, " +
         std::to_string(s.modes) + " SYSTEM MODES TRACKED\n";
  out += " " + system_method_line(s) + '\n';
  const solve::CriticalSpeed& c = s.critical;
  if (c.kind == solve::CriticalSpeed::Kind::stable) {
    out += " STABLE OVER THE WHOLE RANGE " + g9(s.from) + " TO " + g9(s.to) + unit + '\n';
  } else {
    if (c.kind == solve::CriticalSpeed::Kind::unstable_everywhere)
      out += " UNSTABLE AT EVERY SPEED: MODE " + std::to_string(c.mode + 1) + " HAS A POSITIVE REAL PART AT " + g9(s.from) + unit;
    else
      out += " CRITICAL SPEED " + g9(c.velocity) + unit + " (MODE " + std::to_string(c.mode + 1) + ", BRACKET " +
             g9(c.bracket_lo) + " - " + g9(c.bracket_hi) + unit + ")";
    std::string principal;
    for (std::size_t k = 0; k < c.principal_u.size(); ++k) principal += (k ? ", " : "") + std::to_string(c.principal_u[k]);
    out += "\n   EIGENVALUE " + g9(c.eigenvalue.real()) + (c.eigenvalue.imag() < 0 ? " - " : " + ") +
           g9(std::abs(c.eigenvalue.imag())) + "i, FREQUENCY " + g9(c.frequency_hz) + " HZ, PRINCIPAL U-COORDINATES " +
           principal + '\n';
  }
  if (!s.sensitivities.empty()) {
    out += " SENSITIVITY OF THE CRITICAL MODE (D RE(LAMBDA)/DP * P, LARGEST FIRST";
    if (s.sensitivities.size() > kPrintedSensitivities)
      out += "; " + std::to_string(kPrintedSensitivities) + " OF " + std::to_string(s.sensitivities.size()) + ", ALL IN THE JSON";
    out += ")\n";
    const auto n = std::min(s.sensitivities.size(), kPrintedSensitivities);
    out += sensitivity_table({s.sensitivities.begin(), s.sensitivities.begin() + static_cast<std::ptrdiff_t>(n)});
  }
  return out;
}

}  // namespace dynalist::report
