// `dynalist study`: options, the local run on every core, the Slurm submission, one task of a
// planned study, and the assembly of results.csv, results.json and the plots.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>

#include "dynalist/cli/progress_line.hpp"
#include "dynalist/cli/study.hpp"
#include "dynalist/cli/study_response.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/cli/text_file.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/core/format.hpp"
#include "dynalist/core/parallel.hpp"
#include "dynalist/plot/study_plots.hpp"
#include "dynalist/request/sweep_parameters.hpp"
#include "dynalist/study/study.hpp"
#include "sweep_options.hpp"
#include "system_method_options.hpp"

namespace dynalist::cli {
namespace {

namespace fs = std::filesystem;

// A task aims at this much work, so that scheduling overhead stays small next to it.
constexpr double kTaskSeconds = 60.0;

std::string read_text(const std::string& path, bool deck) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (deck) throw InputError(SourceLoc{path, 0, 0}, "cannot read the deck");
    throw DataFileError(path, "cannot read");
  }
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The plan's sweep: the dense system at each speed, or its K rightmost modes by the sparse path.
study::PointEngine sweep_engine(const study::Plan& plan) {
  study::PointEngine e;
  const int count = plan.least_damped;
  e.sample = [count](const std::vector<deck::Case>& cases, double v) {
    return count > 0 ? sparse_sweep_sample(cases, v, count) : sweep_sample(cases, v);
  };
  e.sensitivities = [count](const std::vector<deck::Case>& cases, double v, int column) {
    std::vector<study::SensitivityRow> rows;
    for (const Sensitivity& s : count > 0 ? sparse_sensitivities(cases, v, column, count) : sensitivities(cases, v, column))
      rows.push_back({s.parameter.name, s.parameter.value, s.derivative.real(), s.derivative.imag(), s.relative});
    return rows;
  };
  e.response_rms = response_rms;
  return e;
}

std::string sh_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs a shell command, returning its standard output; the exit status goes to `status`.
std::string run_shell(const std::string& command, int& status) {
  std::string output;
  FILE* p = popen(command.c_str(), "r");
  if (!p) throw DataFileError("sbatch", "cannot start: " + command);
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) output.append(buf, n);
  const int raw = pclose(p);
  status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128;
  return output;
}

std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("dynalist") : p.string();
}

// results.csv, results.json and the plots from the point files.
void assemble(const study::Study& s, std::ostream& out) {
  const std::vector<study::PointResult> points = s.collect();
  const fs::path dir = s.folder();
  write_text_atomic((dir / "results.csv").string(), study::results_csv(s.plan(), points));
  plot::StudyPlotJob job;
  job.title = s.deck().title;
  for (const auto& a : s.plan().axes) {
    job.axis_names.push_back(a.name);
    job.axis_values.push_back(a.values());
  }
  for (const auto& r : points) job.critical_speed.push_back(r.kind == "critical" ? r.critical_speed : std::nan(""));
  auto sink = plot::PlotSink::open((dir / "").string());
  plot::render_study_plots(job, *sink);
  sink->close();
  std::vector<std::string> plots;
  for (const auto& f : sink->files()) plots.push_back(fs::path(f).filename().string());
  const std::string rms_of = s.plan().look.empty() ? "" : study_rms_of(s.deck());
  write_text_atomic((dir / "results.json").string(), study::results_json(s.plan(), s.deck().title, points, plots, rms_of));
  long critical = 0;
  for (const auto& r : points) critical += r.kind == "critical";
  out << " DYNALIST STUDY  " << s.deck().title << '\n'
      << " " << points.size() << " POINTS, " << critical << " WITH A CRITICAL SPEED IN " << format_double("%.9g", s.plan().from)
      << " TO " << format_double("%.9g", s.plan().to) << '\n'
      << " RESULTS " << (dir / "results.csv").string() << '\n';
}

study::Study open_planned(const std::string& dir) {
  const std::string file = (fs::path(dir) / "plan.json").string();
  return study::Study(study::read_plan_json(read_text(file, false), file), dir);
}

// A batch script running `dynalist study ARGS` with Slurm's output in DIR/slurm/OUTPUT.
std::string job_script(const std::string& exe, const std::string& dir, const std::string& what, const std::string& job,
                       const std::string& output, const std::string& args) {
  return "#!/bin/sh\n# " + what + "\n#SBATCH --job-name=" + job + "\n#SBATCH --output=" + dir + "/slurm/" + output +
         "\nexec " + sh_quote(exe) + " study " + args + "\n";
}

// Submits the array and the dependent assembly; with --wait, the assembly's exit status.
int submit(const study::Study& s, const StudyOptions& o, std::ostream& out, std::ostream& err) {
  const std::string dir = s.folder(), exe = self_path();
  fs::create_directories(fs::path(dir) / "slurm");
  const std::string task_sh = (fs::path(dir) / "study.sbatch").string(), asm_sh = (fs::path(dir) / "assemble.sbatch").string();
  write_text_atomic(task_sh, job_script(exe, dir, "One task of a dynalist study: the points of chunk $SLURM_ARRAY_TASK_ID of plan.json.",
                                        "dynalist-study", "task-%a.out", "--task \"$SLURM_ARRAY_TASK_ID\" " + sh_quote(dir)));
  write_text_atomic(asm_sh, job_script(exe, dir, "Assembles results.csv, results.json and the plots once every task has ended.",
                                       "dynalist-study-assemble", "assemble.out", "--assemble " + sh_quote(dir)));
  const std::string extra = o.sbatch_args.empty() ? "" : " " + o.sbatch_args;
  int status = 0;
  std::string id = run_shell("sbatch --parsable --array=0-" + std::to_string(s.plan().tasks() - 1) + extra + " " + sh_quote(task_sh), status);
  id = id.substr(0, id.find_first_of(";\n"));
  if (status != 0 || id.empty()) throw DataFileError("sbatch", "the job array was not submitted (sbatch exit status " + std::to_string(status) + ")");
  out << " SUBMITTED JOB ARRAY " << id << " (" << s.plan().tasks() << " TASKS OF " << s.plan().chunk << " POINTS)\n";
  out.flush();
  const std::string cmd = "sbatch --parsable" + std::string(o.wait ? " --wait" : "") + " --dependency=afterany:" + id + extra + " " + sh_quote(asm_sh);
  std::string id2 = run_shell(cmd, status);
  id2 = id2.substr(0, id2.find_first_of(";\n"));
  out << " ASSEMBLY JOB " << id2 << '\n';
  if (o.wait) {
    std::ifstream log(fs::path(dir) / "slurm" / "assemble.out");
    std::stringstream text;
    text << log.rdbuf();
    out << text.str();
    if (status != 0) err << dir << ": error: the study's assembly job ended with status " << status << '\n';
    return status;
  }
  if (id2.empty() || status != 0) throw DataFileError("sbatch", "the assembly job was not submitted");
  return 0;
}

int task_threads(const StudyOptions& o) {
  if (o.threads > 0) return o.threads;
  if (const char* n = std::getenv("SLURM_CPUS_PER_TASK")) return std::max(1, std::atoi(n));
  return 1;
}

int run_study(const StudyOptions& o, std::ostream& out, std::ostream& err) {
  const auto progress = make_stderr_progress(o.quiet);
  if (o.task >= 0) {
    const study::Study s = open_planned(o.out);
    const study::PointEngine engine = sweep_engine(s.plan());
    const auto first = static_cast<std::size_t>(o.task) * s.plan().chunk;
    if (first >= s.plan().points())
      throw InputError(SourceLoc{"--task", 0, 0}, "the plan has " + std::to_string(s.plan().tasks()) + " tasks (0 to " + std::to_string(s.plan().tasks() - 1) + ")");
    const std::size_t solved = s.run(first, first + s.plan().chunk, task_threads(o), engine, *progress);
    out << " TASK " << o.task << ": " << solved << " POINTS SOLVED\n";
    return 0;
  }
  if (o.assemble) {
    assemble(open_planned(o.out), out);
    return 0;
  }

  Diagnostics diags;
  study::Plan plan;
  plan.deck_name = o.deck;
  plan.deck_text = read_text(o.deck, true);
  const deck::Deck deck = deck::parse_deck(plan.deck_text, o.deck, diags);
  for (const auto& d : diags.items()) err << format(d) << '\n';
  if (o.list_parameters) {
    for (const auto& p : study::deck_parameters(deck.cases)) out << p.name << " = " << format_double("%.9g", p.value) << '\n';
    return 0;
  }
  for (const auto& v : o.vary) plan.axes.push_back(study::parse_axis(v));
  const request::VelocityRange range = request::sweep_range(deck, {o.from, o.to});
  plan.from = range.from;
  plan.to = range.to;
  plan.steps = o.steps;
  plan.tolerance = o.tolerance;
  plan.sensitivities = o.sensitivities;
  plan.least_damped = o.system_method == SystemMethod::sparse ? o.least_damped : 0;
  plan.look = study::parse_look(o.look);
  plan.at_speed = o.at_speed;
  plan.chunk = o.chunk > 0 ? static_cast<std::size_t>(o.chunk) : 1;
  const std::string dir = fs::absolute(o.out).lexically_normal().string();
  study::Study s(plan, dir);
  if (!plan.look.empty()) check_study_response(s.deck(), plan.look, plan.at_speed);
  const study::PointEngine engine = sweep_engine(plan);

  if (!o.slurm) {
    s.write_plan();
    const int threads = o.threads > 0 ? o.threads : core::default_threads();
    const std::size_t solved = s.run(0, plan.points(), threads, engine, *progress);
    out << " " << solved << " POINTS SOLVED, " << plan.points() - solved << " FROM EARLIER RUNS\n";
    assemble(s, out);
    return 0;
  }
  if (o.chunk <= 0) {
    // Time the first point (its file is kept) to size the chunks at about a minute each.
    s.write_plan();
    const auto t0 = std::chrono::steady_clock::now();
    s.run(0, 1, 1, engine);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    plan.chunk = static_cast<std::size_t>(std::clamp(kTaskSeconds / std::max(seconds, 1e-3), 1.0, static_cast<double>(plan.points())));
    s = study::Study(plan, dir);
  }
  s.write_plan();
  return submit(s, o, out, err);
}

}  // namespace

std::string study_usage() {
  return "usage: dynalist study --vary 'NAME=LO:HI:N[:log]' ... --out DIR [--from V0 --to V1 --steps N]\n"
         "                      [--tolerance T] [--threads N] [--no-sensitivities] [--quiet]\n"
         "                      [--system-method dense|sparse] [--least-damped K]\n"
         "                      [--look U[,U...] ... --at-speed V] DECK\n"
         "       dynalist study --slurm [--chunk K] [--wait] [--sbatch-args 'ARGS'] --vary ... --out DIR DECK\n"
         "       dynalist study --task I DIR        (one chunk of a planned study, for any scheduler)\n"
         "       dynalist study --assemble DIR      (results.csv, results.json and plots from DIR/points)\n"
         "       dynalist study --list-parameters DECK\n"
         "Runs the speed sweep of `dynalist sweep` at every point of the grid (the product of the\n"
         "axes, last fastest) and writes the critical speeds to DIR/results.csv and DIR/results.json;\n"
         "--system-method sparse tracks the K rightmost modes of the sparse system at each speed, as\n"
         "`dynalist sweep` does (for long trains);\n"
         "--look adds the response RMS of those system u-coordinates at speed V from the deck's\n"
         "Segment 4 case (columns rms_uU).\n";
}

ParsedStudy parse_study_options(const std::vector<std::string>& args) {
  ParsedStudy p;
  auto& o = p.options;
  bool least_damped_given = false;
  using namespace detail;
  std::vector<std::string> positional;
  CommandSyntax syntax{
      {
          flag({"-h", "--help"}, p.help),
          {{"--vary"}, true, [&](const std::string&, const std::string& v) {
             o.vary.push_back(v);
             return std::string();
           }},
          text({"--out"}, o.out),
          whole({"--threads"}, o.threads, 1, 1e6, "positive whole number"),
          flag({"--no-sensitivities"}, o.sensitivities, false),
          flag({"--quiet"}, o.quiet),
          flag({"--list-parameters"}, o.list_parameters),
          flag({"--slurm"}, o.slurm),
          flag({"--wait"}, o.wait),
          whole({"--chunk"}, o.chunk, 1, 1e9, "positive whole number"),
          text({"--sbatch-args"}, o.sbatch_args),
          whole({"--task"}, o.task, 0, 1e9, "non-negative whole number"),
          flag({"--assemble"}, o.assemble),
          {{"--look"}, true, [&](const std::string&, const std::string& v) {
             o.look.push_back(v);
             return std::string();
           }},
          {{"--at-speed"}, true, [&](const std::string& name, const std::string& v) {
             double speed = 0;
             if (!parse_number(v, speed) || !(speed > 0)) return name + " needs a speed greater than 0, not '" + v + "'";
             o.at_speed = speed;
             return std::string();
           }},
      },
      [&](const std::string& a) {
        positional.push_back(a);
        return std::string();
      },
      [](const std::string& a) { return "unknown study option " + a; }};
  for (auto& spec : sweep_range_options(o.from, o.to, o.tolerance, o.steps)) syntax.options.push_back(std::move(spec));
  for (auto& spec : system_method_options(o.system_method, o.least_damped, least_damped_given))
    syntax.options.push_back(std::move(spec));
  p.error = parse_command_line(args, syntax);
  if (!p.error.empty() || p.help) return p;
  const bool planned = o.task >= 0 || o.assemble;
  if (positional.size() > 1) p.error = "more than one " + std::string(planned ? "folder" : "deck") + " given";
  else if (positional.empty()) p.error = planned ? "no study folder given" : "no deck given";
  else if (planned) o.out = positional[0];
  else o.deck = positional[0];
  if (!p.error.empty() || planned || o.list_parameters) return p;
  if (o.vary.empty()) p.error = "give at least one --vary 'NAME=LO:HI:N'";
  else if (o.out.empty()) p.error = "give the study folder (--out DIR)";
  else if (!(p.error = check_sweep_range(o.from, o.to, o.tolerance)).empty()) return p;
  else if (!(p.error = check_system_method(o.system_method, least_damped_given)).empty()) return p;
  else if (!(p.error = check_tracked_modes(o.least_damped, "study")).empty()) return p;
  else if ((o.wait || o.chunk > 0 || !o.sbatch_args.empty()) && !o.slurm) p.error = "--wait, --chunk and --sbatch-args go with --slurm";
  else if (o.look.empty() != (o.at_speed == 0)) p.error = "--look and --at-speed go together (the response RMS of LOOK coordinates at one speed)";
  return p;
}

int run_study_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  const ParsedStudy parsed = parse_study_options(args);
  if (parsed.help) {
    out << study_usage();
    return 0;
  }
  if (!parsed.error.empty()) {
    err << "dynalist study: error: " << parsed.error << '\n' << study_usage();
    return static_cast<int>(ExitStatus::input_error);
  }
  const StudyOptions& o = parsed.options;
  try {
    return run_study(o, out, err);
  } catch (const InputError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::input_error);
  } catch (const DataFileError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::datafile_error);
  } catch (const NumericalError& e) {
    err << e.formatted() << '\n';
    return static_cast<int>(ExitStatus::numerical_failure);
  } catch (const std::bad_alloc&) {
    err << (o.deck.empty() ? o.out : o.deck) << ": error: out of memory\n";
    return static_cast<int>(ExitStatus::numerical_failure);
  }
}

}  // namespace dynalist::cli
