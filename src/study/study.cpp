// Solving, storing and assembling the points of a study (study.hpp).
#include "dynalist/study/study.hpp"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/core/output_file.hpp"
#include "dynalist/core/parallel.hpp"
#include "dynalist/datafile/file_system.hpp"

namespace dynalist::study {
namespace {

std::string g9(double v) { return format_double("%.9g", v); }

nlohmann::json point_json(const PointResult& r, const std::string& fingerprint, const std::vector<int>& look) {
  nlohmann::json sens = nlohmann::json::array();
  for (const auto& s : r.sensitivities)
    sens.push_back({{"parameter", s.parameter}, {"value", s.value}, {"d_re", s.d_re}, {"d_im", s.d_im},
                    {"relative", s.relative}});
  nlohmann::json j = {{"fingerprint", fingerprint}, {"index", r.index}, {"values", r.values}, {"kind", r.kind}};
  if (r.kind != "stable") {
    j["mode"] = r.mode;
    j["re"] = r.eigenvalue.real();
    j["im"] = r.eigenvalue.imag();
    j["frequency_hz"] = r.frequency_hz;
    j["damping_ratio"] = r.damping_ratio;
  }
  if (r.kind == "critical") {
    j["critical_speed"] = r.critical_speed;
    j["bracket"] = {r.bracket_lo, r.bracket_hi};
  }
  for (std::size_t k = 0; k < look.size() && k < r.rms.size(); ++k) j[rms_column(look[k])] = r.rms[k];
  j["sensitivities"] = sens;
  return j;
}

PointResult point_from_json(const nlohmann::json& j, const std::vector<int>& look) {
  PointResult r;
  r.index = j.at("index").get<std::size_t>();
  r.values = j.at("values").get<std::vector<double>>();
  r.kind = j.at("kind").get<std::string>();
  if (r.kind != "stable" && r.kind != "critical" && r.kind != "unstable") throw std::runtime_error("unknown kind");
  if (r.kind != "stable") {
    r.mode = j.at("mode").get<int>();
    r.eigenvalue = {j.at("re").get<double>(), j.at("im").get<double>()};
    r.frequency_hz = j.at("frequency_hz").get<double>();
    r.damping_ratio = j.at("damping_ratio").get<double>();
  }
  if (r.kind == "critical") {
    r.critical_speed = j.at("critical_speed").get<double>();
    r.bracket_lo = j.at("bracket").at(0).get<double>();
    r.bracket_hi = j.at("bracket").at(1).get<double>();
  }
  for (int u : look) r.rms.push_back(j.at(rms_column(u)).get<double>());
  for (const auto& s : j.at("sensitivities"))
    r.sensitivities.push_back({s.at("parameter").get<std::string>(), s.at("value").get<double>(),
                               s.at("d_re").get<double>(), s.at("d_im").get<double>(), s.at("relative").get<double>()});
  return r;
}

void write_file(const std::string& path, const std::string& text) {
  datafile::real_file_system()->write_atomic(path, std::vector<unsigned char>(text.begin(), text.end()));
}

}  // namespace

Study::Study(Plan plan, std::string folder) : plan_(std::move(plan)), folder_(std::move(folder)) {
  Diagnostics quiet;  // the deck's warnings are the normal run's; the command shows them once
  deck_ = deck::parse_deck(plan_.deck_text, plan_.deck_name, quiet);
  for (const Axis& a : plan_.axes) targets_.push_back(resolve(deck_.cases, a.name, SourceLoc{plan_.deck_name, 0, 0}));
}

std::vector<deck::Case> Study::cases_at(std::size_t index) const {
  std::vector<deck::Case> cases = deck_.cases;
  const std::vector<double> v = plan_.values(index);
  for (std::size_t k = 0; k < v.size(); ++k)
    for (const Parameter& p : targets_[k]) apply(cases, p, v[k]);
  return cases;
}

PointResult Study::solve(std::size_t index, const PointEngine& engine) const {
  const std::vector<deck::Case> cases = cases_at(index);
  const solve::SweepEvaluator eval = [&](double v) { return engine.sample(cases, v); };
  const solve::TrackedSweep sweep = solve::run_sweep(eval, solve::velocity_grid(plan_.from, plan_.to, plan_.steps), 1);
  const solve::CriticalSpeed crit = solve::find_critical_speed(eval, sweep, plan_.tolerance);
  PointResult r;
  r.index = index;
  r.values = plan_.values(index);
  using Kind = solve::CriticalSpeed::Kind;
  r.kind = crit.kind == Kind::stable ? "stable" : crit.kind == Kind::critical ? "critical" : "unstable";
  if (crit.kind != Kind::stable) {
    r.mode = crit.mode + 1;
    r.eigenvalue = crit.eigenvalue;
    r.frequency_hz = crit.frequency_hz;
    r.damping_ratio = solve::damping_ratio(crit.eigenvalue);
    if (plan_.sensitivities && engine.sensitivities) r.sensitivities = engine.sensitivities(cases, crit.velocity, crit.column);
  }
  if (crit.kind == Kind::critical) {
    r.critical_speed = crit.velocity;
    r.bracket_lo = crit.bracket_lo;
    r.bracket_hi = crit.bracket_hi;
  }
  if (!plan_.look.empty()) {
    if (!engine.response_rms) throw std::logic_error("Study::solve: the plan asks for RMS and the engine has no response");
    r.rms = engine.response_rms(cases, plan_.at_speed, plan_.look);
    if (r.rms.size() != plan_.look.size()) throw std::logic_error("Study::solve: one RMS per look coordinate expected");
  }
  return r;
}

std::string Study::point_path(std::size_t index) const {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.json", index);
  return (std::filesystem::path(folder_) / "points" / name).string();
}

void Study::write_point(const PointResult& r) const {
  const nlohmann::json j = point_json(r, plan_.fingerprint(), plan_.look);
  write_file(point_path(r.index), j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

std::optional<PointResult> Study::read_point(std::size_t index) const {
  std::ifstream in(point_path(index), std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    if (j.at("fingerprint").get<std::string>() != plan_.fingerprint()) return std::nullopt;
    PointResult r = point_from_json(j, plan_.look);
    if (r.index != index || r.values != plan_.values(index)) return std::nullopt;
    return r;
  } catch (const std::exception&) {
    return std::nullopt;  // unreadable or foreign: solved again
  }
}

std::size_t Study::run(std::size_t first, std::size_t last, int threads, const PointEngine& engine,
                       core::Progress& progress) const {
  last = std::min(last, plan_.points());
  std::vector<std::size_t> todo;
  for (std::size_t i = first; i < last; ++i)
    if (!read_point(i)) todo.push_back(i);
  core::create_output_folder((std::filesystem::path(folder_) / "points").string(), "study folder");
  const long total = static_cast<long>(last - first);
  std::atomic<long> done{total - static_cast<long>(todo.size())};
  progress.step("study point", done.load(), total);
  core::parallel_for(todo.size(), threads, [&](std::size_t k) {
    write_point(solve(todo[k], engine));
    progress.step("study point", ++done, total);
  });
  return todo.size();
}

std::vector<PointResult> Study::collect() const {
  std::vector<PointResult> out;
  for (std::size_t i = 0; i < plan_.points(); ++i) {
    std::optional<PointResult> r = read_point(i);
    if (!r) throw DataFileError(point_path(i), "point " + std::to_string(i) + " of the study is missing or not of this plan");
    out.push_back(std::move(*r));
  }
  return out;
}

void Study::write_plan() const {
  core::create_output_folder(folder_, "study folder");
  write_file((std::filesystem::path(folder_) / "plan.json").string(), plan_json(plan_));
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string rms_column(int u) { return "rms_u" + std::to_string(u); }

std::string results_csv(const Plan& plan, const std::vector<PointResult>& points) {
  std::ostringstream o;
  for (const Axis& a : plan.axes) o << csv_field(a.name) << ',';
  o << "critical_speed,kind,mode,frequency_hz,damping_ratio";
  for (int u : plan.look) o << ',' << rms_column(u);
  o << '\n';
  for (const PointResult& r : points) {
    for (double v : r.values) o << g9(v) << ',';
    o << (r.kind == "critical" ? g9(r.critical_speed) : "") << ',' << r.kind << ',';
    if (r.kind == "stable") o << ",,";
    else o << r.mode << ',' << g9(r.frequency_hz) << ',' << g9(r.damping_ratio);
    for (double v : r.rms) o << ',' << g9(v);
    o << '\n';
  }
  return o.str();
}

std::string results_json(const Plan& plan, const std::string& title, const std::vector<PointResult>& points,
                         const std::vector<std::string>& plots, const std::string& rms_of) {
  nlohmann::json axes = nlohmann::json::array();
  for (const Axis& a : plan.axes)
    axes.push_back({{"name", a.name}, {"lo", a.lo}, {"hi", a.hi}, {"count", a.count},
                    {"spacing", a.log ? "log" : "linear"}, {"values", a.values()}});
  nlohmann::json rows = nlohmann::json::array();
  for (const PointResult& r : points) {
    nlohmann::json row = point_json(r, "", plan.look);
    row.erase("fingerprint");
    nlohmann::json named = nlohmann::json::object();
    for (std::size_t k = 0; k < plan.axes.size(); ++k) named[plan.axes[k].name] = r.values[k];
    row["parameters"] = named;
    rows.push_back(std::move(row));
  }
  nlohmann::json j = {{"program", "dynalist"}, {"command", "study"},      {"deck", plan.deck_name},
                      {"title", title},        {"axes", axes},            {"from", plan.from},
                      {"to", plan.to},         {"steps", plan.steps},     {"tolerance", plan.tolerance},
                      {"system_method", plan.least_damped > 0 ? "sparse" : "dense"},
                      {"points", rows},        {"plots", plots}};
  if (plan.least_damped > 0) j["least_damped"] = plan.least_damped;
  if (!plan.look.empty()) {
    nlohmann::json columns = nlohmann::json::array();
    for (int u : plan.look) columns.push_back(rms_column(u));
    j["response"] = {{"look", plan.look}, {"at_speed", plan.at_speed}, {"rms_of", rms_of}, {"columns", columns}};
  }
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace dynalist::study
