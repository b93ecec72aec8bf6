// CSV tables of a run from its JSON cases (csv_tables.hpp).
#include "dynalist/report/csv_tables.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace dynalist::report {
namespace {

using json = nlohmann::json;

std::string row(const std::vector<json>& fields) {
  std::string s;
  for (std::size_t k = 0; k < fields.size(); ++k) s += (k ? "," : "") + csv_field(fields[k]);
  return s + '\n';
}

std::string header(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k) s += (k ? "," : "") + names[k];
  return s + '\n';
}

std::string stem(int case_number, const char* what) {
  char b[64];
  std::snprintf(b, sizeof b, "case%02d_%s", case_number, what);
  return b;
}
std::string stem(int case_number, int u, const char* what) {
  char b[64];
  std::snprintf(b, sizeof b, "case%02d_u%03d_%s", case_number, u, what);
  return b;
}

const json& empty_array() {
  static const json a = json::array();
  return a;
}
const json& array_at(const json& object, const char* key) {
  const auto it = object.find(key);
  return it != object.end() && it->is_array() ? *it : empty_array();
}

// Columns of equal-length arrays of one curve, one row per index.
std::string columns(const json& curve, const std::vector<std::string>& keys) {
  std::string s = header(keys);
  std::size_t n = 0;
  for (const auto& k : keys) n = std::max(n, array_at(curve, k.c_str()).size());
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<json> fields;
    for (const auto& k : keys) {
      const json& a = array_at(curve, k.c_str());
      fields.push_back(i < a.size() ? a[i] : json(nullptr));
    }
    s += row(fields);
  }
  return s;
}

// A modes table: component (Segment 1 only), mode, re, im, magnitude, frequency, damping,
// principal coordinates (as many columns as the longest list), residual (sparse Segment 3).
std::string modes_table(const json& modes, const json* component, bool residual) {
  std::size_t principal = 0;
  for (const json& m : modes) principal = std::max(principal, array_at(m, "principal_u").size());
  std::vector<std::string> names;
  if (component) names.push_back("component");
  for (const char* n : {"mode", "re", "im", "magnitude", "frequency_hz", "damping_ratio"}) names.emplace_back(n);
  for (std::size_t k = 1; k <= principal; ++k) names.push_back("principal_u_" + std::to_string(k));
  if (residual) names.emplace_back("residual");
  std::string s = header(names);
  for (const json& m : modes) {
    std::vector<json> f;
    if (component) f.push_back(*component);
    const json& ev = array_at(m, "eigenvalue");
    f.push_back(m.value("number", json(nullptr)));
    f.push_back(ev.size() > 0 ? ev[0] : json(nullptr));
    f.push_back(ev.size() > 1 ? ev[1] : json(nullptr));
    for (const char* k : {"magnitude", "frequency_hz", "damping_ratio"}) f.push_back(m.value(k, json(nullptr)));
    const json& p = array_at(m, "principal_u");
    for (std::size_t k = 0; k < principal; ++k) f.push_back(k < p.size() ? p[k] : json(nullptr));
    if (residual) f.push_back(m.value("residual", json(nullptr)));
    s += row(f);
  }
  return s;
}

}  // namespace

std::string csv_field(const json& value) {
  if (value.is_null()) return "";
  if (!value.is_string()) return value.dump();
  const auto& s = value.get_ref<const std::string&>();
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + '"';
}

std::vector<CsvTable> csv_tables(const json& cases) {
  std::vector<CsvTable> out;
  std::map<std::string, int> seen;
  auto add = [&](const std::string& name, std::string text) {
    const int n = ++seen[name];
    out.push_back({n == 1 ? name + ".csv" : name + "_" + std::to_string(n) + ".csv", std::move(text)});
  };
  for (const json& c : cases) {
    const int number = c.value("case", 0), segment = c.value("segment", 0);
    if (segment == 1 && c.contains("modes")) {
      const json component = c.value("component", json(nullptr));
      add(stem(number, "component_modes"), modes_table(c["modes"], &component, false));
    } else if (segment == 3 && c.contains("modes")) {
      add(stem(number, "system_modes"), modes_table(c["modes"], nullptr, false));
    } else if (segment == 3 && c.contains("least_damped")) {
      add(stem(number, "system_modes"), modes_table(c["least_damped"], nullptr, true));
    } else if (segment == 4) {
      for (const json& f : array_at(c, "frequency_response"))
        add(stem(number, f.value("u", 0), "freq"), columns(f, {"freq_hz", "amplitude", "phase_lag_deg"}));
      for (const json& f : array_at(c, "psd")) add(stem(number, f.value("u", 0), "psd"), columns(f, {"freq_hz", "input", "response"}));
      for (const json& f : array_at(c, "sine")) add(stem(number, f.value("u", 0), "sine"), columns(f, {"freq_hz", "input", "response"}));
      if (!array_at(c, "psd").empty()) {
        const std::vector<std::string> keys{"u", "rms", "median_frequency_hz", "input_rms", "input_median_frequency_hz"};
        std::string s = header(keys);
        for (const json& f : array_at(c, "psd")) {
          std::vector<json> fields;
          for (const auto& k : keys) fields.push_back(f.value(k, json(nullptr)));
          s += row(fields);
        }
        add(stem(number, "psd_statistics"), std::move(s));
      }
      if (const auto p = c.find("periodic"); p != c.end() && p->is_object()) {
        std::string extremes = header({"signal", "max", "t_max", "min", "t_min", "rms"});
        auto extreme = [&](const json& curve, const std::string& signal) {
          std::vector<json> fields{signal};
          for (const char* k : {"max", "t_max", "min", "t_min", "rms"}) fields.push_back(curve.value(k, json(nullptr)));
          extremes += row(fields);
        };
        if (const auto in = p->find("input"); in != p->end() && in->is_object()) {
          add(stem(number, "periodic_input"), columns(*in, {"time", "input"}));
          extreme(*in, "input");
        }
        for (const json& r : array_at(*p, "response")) {
          add(stem(number, r.value("u", 0), "periodic"), columns(r, {"time", "response"}));
          extreme(r, "u" + std::to_string(r.value("u", 0)));
        }
        add(stem(number, "periodic_extremes"), std::move(extremes));
      }
    }
  }
  return out;
}

}  // namespace dynalist::report
