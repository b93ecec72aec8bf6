// Segment 4 JSON: every value the listing prints, at full precision.
#include "dynalist/report/json_response.hpp"

#include <vector>

namespace dynalist::report {
namespace {

std::vector<double> list(const Vec& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json periodic(const solve::PeriodicCurve& c) {
  nlohmann::json j;
  if (c.u >= 0) j["u"] = c.u + 1;
  j["time"] = list(c.time);
  j[c.u >= 0 ? "response" : "input"] = list(c.value);
  j["a0_over_2"] = c.series.a0_over_2;
  j["a"] = list(c.series.a);
  j["b"] = list(c.series.b);
  j["max"] = c.max;
  j["t_max"] = c.t_max;
  j["min"] = c.min;
  j["t_min"] = c.t_min;
  j["rms"] = c.rms;
  return j;
}

}  // namespace

nlohmann::json response_json(const solve::ResponseRequest& request, const solve::ResponseResult& result) {
  static const char* kinds[] = {"displacement", "velocity", "acceleration"};
  nlohmann::json j;
  j["kind"] = kinds[request.kind >= 0 && request.kind <= 2 ? request.kind : 0];
  j["static_correction"] = result.static_correction_applied;
  j["frequency_response"] = nlohmann::json::array();
  for (const solve::FrequencyCurve& c : result.frequency) {
    std::vector<double> amp, lag;
    for (Eigen::Index k = 0; k < c.response.size(); ++k) {
      amp.push_back(std::abs(c.response(k)));
      lag.push_back(solve::phase_lag_degrees(c.response(k)));
    }
    j["frequency_response"].push_back({{"u", c.u + 1}, {"freq_hz", list(c.freq_hz)}, {"amplitude", amp},
                                       {"phase_lag_deg", lag}});
  }
  j["psd"] = nlohmann::json::array();
  for (const solve::PsdCurve& c : result.psd)
    j["psd"].push_back({{"u", c.u + 1},
                        {"freq_hz", list(c.freq_hz)},
                        {"input", list(c.input)},
                        {"response", list(c.response)},
                        {"rms", c.rms},
                        {"input_rms", c.input_rms},
                        {"median_frequency_hz", c.median_hz},
                        {"input_median_frequency_hz", c.input_median_hz}});
  j["sine"] = nlohmann::json::array();
  for (const solve::SineCurve& c : result.sine)
    j["sine"].push_back({{"u", c.u + 1}, {"freq_hz", list(c.freq_hz)}, {"input", list(c.input)}, {"response", list(c.response)}});
  if (result.input_wave) {
    nlohmann::json p;
    p["period"] = request.period;
    p["input"] = periodic(*result.input_wave);
    p["response"] = nlohmann::json::array();
    for (const solve::PeriodicCurve& c : result.periodic) p["response"].push_back(periodic(c));
    j["periodic"] = p;
  }
  j["warnings"] = result.warnings;
  return j;
}

}  // namespace dynalist::report
