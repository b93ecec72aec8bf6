// The grid and the plan file of a study (plan.hpp).
#include "dynalist/study/plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "dynalist/core/error.hpp"

namespace dynalist::study {
namespace {

bool number(const std::string& text, double& out) {
  if (text.empty()) return false;
  std::size_t used = 0;
  try {
    out = std::stod(text, &used);
  } catch (const std::exception&) {
    return false;
  }
  return used == text.size() && std::isfinite(out);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts(1);
  for (char c : s) {
    if (c == sep) parts.emplace_back();
    else parts.back() += c;
  }
  return parts;
}

nlohmann::json sweep_part(const Plan& p) {
  nlohmann::json axes = nlohmann::json::array();
  for (const Axis& a : p.axes)
    axes.push_back({{"name", a.name}, {"lo", a.lo}, {"hi", a.hi}, {"count", a.count}, {"log", a.log}});
  return {{"deck", p.deck_name}, {"deck_text", p.deck_text}, {"axes", axes},   {"from", p.from},
          {"to", p.to},          {"steps", p.steps},         {"tolerance", p.tolerance},
          {"sensitivities", p.sensitivities}};
}

nlohmann::json results_part(const Plan& p) {
  nlohmann::json j = sweep_part(p);
  if (!p.look.empty()) {
    j["look"] = p.look;
    j["at_speed"] = p.at_speed;
  }
  if (p.least_damped > 0) {
    j["system_method"] = "sparse";
    j["least_damped"] = p.least_damped;
  }
  return j;
}

[[noreturn]] void axis_error(const std::string& message) { throw InputError(SourceLoc{"--vary", 0, 0}, message); }
[[noreturn]] void look_error(const std::string& message) { throw InputError(SourceLoc{"--look", 0, 0}, message); }

}  // namespace

std::vector<double> Axis::values() const {
  std::vector<double> v(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double t = count == 1 ? 0.0 : static_cast<double>(k) / (count - 1);
    v[static_cast<std::size_t>(k)] = log ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
  }
  if (count > 1) v.back() = hi;
  return v;
}

Axis parse_axis(const std::string& text) {
  const std::string form = "'" + text + "' is not NAME=LO:HI:N (or NAME=LO:HI:N:log)";
  const std::size_t eq = text.rfind('=');
  if (eq == std::string::npos || eq == 0) axis_error(form);
  Axis a;
  a.name = text.substr(0, eq);
  const std::vector<std::string> f = split(text.substr(eq + 1), ':');
  double n = 0;
  if (f.size() < 3 || f.size() > 4 || !number(f[0], a.lo) || !number(f[1], a.hi) || !number(f[2], n) ||
      (f.size() == 4 && f[3] != "log"))
    axis_error(form);
  if (n < 1 || n > 1e6 || n != std::floor(n))
    axis_error(a.name + ": the number of points must be a whole number from 1 to 1000000");
  a.count = static_cast<int>(n);
  a.log = f.size() == 4;
  if (a.count == 1 && a.lo != a.hi) axis_error(a.name + ": one point needs LO = HI");
  if (a.log && !(a.lo * a.hi > 0)) axis_error(a.name + ": log spacing needs LO and HI of one sign, not 0");
  return a;
}

std::vector<int> parse_look(const std::vector<std::string>& given) {
  std::vector<int> look;
  for (const std::string& text : given)
    for (const std::string& part : split(text, ',')) {
      double u = 0;
      if (!number(part, u) || u < 1 || u > 1e9 || u != std::floor(u))
        look_error("'" + part + "' is not a system u-coordinate number (1, 2, ... as in SHAKE's LOOK)");
      const int n = static_cast<int>(u);
      if (std::find(look.begin(), look.end(), n) != look.end()) look_error("u" + std::to_string(n) + " is given twice");
      look.push_back(n);
    }
  return look;
}

std::size_t Plan::points() const {
  std::size_t n = 1;
  for (const Axis& a : axes) n *= static_cast<std::size_t>(a.count);
  return n;
}

std::size_t Plan::tasks() const { return (points() + chunk - 1) / chunk; }

std::vector<double> Plan::values(std::size_t index) const {
  std::vector<double> v(axes.size());
  for (std::size_t k = axes.size(); k-- > 0;) {
    const auto n = static_cast<std::size_t>(axes[k].count);
    v[k] = axes[k].values()[index % n];
    index /= n;
  }
  return v;
}

std::string Plan::fingerprint() const {
  // FNV-1a 64 over the canonical JSON of the result-deciding fields.
  const std::string text = results_part(*this).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string plan_json(const Plan& plan) {
  nlohmann::json j = results_part(plan);
  j["program"] = "dynalist";
  j["kind"] = "study plan";
  j["chunk"] = plan.chunk;
  j["points"] = plan.points();
  j["tasks"] = plan.tasks();
  j["fingerprint"] = plan.fingerprint();
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

Plan read_plan_json(const std::string& text, const std::string& file) {
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("kind", "") != "study plan") throw DataFileError(file, "not a dynalist study plan");
    Plan p;
    p.deck_name = j.at("deck").get<std::string>();
    p.deck_text = j.at("deck_text").get<std::string>();
    for (const auto& a : j.at("axes")) {
      Axis axis;
      axis.name = a.at("name").get<std::string>();
      axis.lo = a.at("lo").get<double>();
      axis.hi = a.at("hi").get<double>();
      axis.count = a.at("count").get<int>();
      axis.log = a.at("log").get<bool>();
      if (axis.count < 1) throw DataFileError(file, "an axis has no points");
      p.axes.push_back(std::move(axis));
    }
    p.from = j.at("from").get<double>();
    p.to = j.at("to").get<double>();
    p.steps = j.at("steps").get<int>();
    p.tolerance = j.at("tolerance").get<double>();
    p.sensitivities = j.at("sensitivities").get<bool>();
    if (j.contains("look")) {
      p.look = j.at("look").get<std::vector<int>>();
      p.at_speed = j.at("at_speed").get<double>();
    }
    if (j.contains("system_method")) {
      if (j.at("system_method").get<std::string>() != "sparse")
        throw DataFileError(file, "system_method is 'sparse' or absent (the dense system)");
      p.least_damped = j.at("least_damped").get<int>();
      if (p.least_damped < 1) throw DataFileError(file, "least_damped must be at least 1");
    }
    p.chunk = j.at("chunk").get<std::size_t>();
    if (p.chunk < 1) throw DataFileError(file, "the chunk must be at least one point");
    if (j.at("fingerprint").get<std::string>() != p.fingerprint())
      throw DataFileError(file, "the plan's fingerprint does not match its contents (edited by hand?)");
    return p;
  } catch (const nlohmann::json::exception& e) {
    throw DataFileError(file, std::string("not a readable study plan: ") + e.what());
  }
}

}  // namespace dynalist::study
