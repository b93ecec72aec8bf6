// `dynalist compare`: options, reading the two listings, the report.
#include "dynalist/cli/compare_command.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "option_table.hpp"

namespace dynalist::cli {
namespace {

constexpr int kEqual = 0, kDiffers = 1, kTrouble = 2;


}  // namespace

std::string read_listing_text(const std::string& path, std::string& text, std::size_t max_bytes) {
  text.clear();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::strerror(errno);
  std::string reason;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) reason = std::strerror(EISDIR);
  const std::string too_long = "longer than " + std::to_string(max_bytes) + " bytes (is it a listing?)";
  if (reason.empty() && S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) reason = too_long;
  char buf[65536];
  while (reason.empty()) {  // to the end: a pipe delivers the listing in pieces
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) reason = std::strerror(errno);
    if (got <= 0) break;
    text.append(buf, static_cast<std::size_t>(got));
    if (text.size() > max_bytes) reason = too_long;  // a device such as /dev/zero never ends
  }
  ::close(fd);
  if (!reason.empty()) text.clear();
  return reason;
}

namespace {

const char* kind_name(compare::FindingKind k) {
  switch (k) {
    case compare::FindingKind::number: return "number";
    case compare::FindingKind::text: return "text";
    case compare::FindingKind::count: return "count";
    case compare::FindingKind::missing_in_new: return "missing_in_new";
    case compare::FindingKind::extra_in_new: return "extra_in_new";
    case compare::FindingKind::unreadable: return "unreadable";
  }
  return "?";
}

std::string where(const std::string& name, int line) { return name + ':' + (line > 0 ? std::to_string(line) : "-") + ':'; }

}  // namespace

std::string compare_usage() {
  return "usage: dynalist compare [--digits N | --rtol R] [--ulps U] [--complete] [--json] OLD NEW\n"
         "Compares two listings number by number, aligned by their headings and row labels.\n"
         "OLD may be typed or scanned from an old printout (or an excerpt of one). A number is\n"
         "equal when it agrees to the precision printed (within U units of the last digit of the\n"
         "less precise of the two, default 0.5), to N significant digits with --digits, or within\n"
         "the relative tolerance R with --rtol. Whole numbers (coordinates, counts) must be equal.\n"
         "--complete: OLD is a whole listing, so what only NEW has differs too.\n"
         "--json: the differences and the summary as JSON on standard output.\n"
         "Exit status: 0 equal, 1 different, 2 a file cannot be read or a usage error.\n";
}

ParsedCompare parse_compare_options(const std::vector<std::string>& args) {
  ParsedCompare p;
  std::vector<std::string> files;
  using namespace detail;
  const auto positive = [](std::vector<std::string> names, double& target) {
    return OptionSpec{std::move(names), true, [&target](const std::string& name, const std::string& v) {
                        double d = 0;
                        if (!parse_number(v, d) || d <= 0) return name + " needs a positive number, not '" + v + "'";
                        target = d;
                        return std::string();
                      }};
  };
  const CommandSyntax syntax{
      {
          flag({"-h", "--help"}, p.help),
          flag({"--json"}, p.json),
          flag({"--complete"}, p.options.complete),
          whole({"--digits"}, p.options.digits, 1, 17, "whole number from 1 to 17"),
          positive({"--rtol"}, p.options.rtol),
          positive({"--ulps"}, p.options.ulps),
      },
      [&files](const std::string& a) {
        files.push_back(a);
        return std::string();
      },
      [](const std::string& a) { return "unknown compare option '" + a + "'"; }};
  p.error = parse_command_line(args, syntax);
  if (!p.error.empty() || p.help) return p;
  if (p.options.digits > 0 && p.options.rtol > 0) {
    p.error = "give --digits or --rtol, not both";
  } else if (files.size() != 2) {
    p.error = "expected two listings, OLD and NEW (found " + std::to_string(files.size()) + ")";
  } else {
    p.old_path = files[0];
    p.new_path = files[1];
  }
  return p;
}

std::string format_finding(const compare::Finding& f, const std::string& old_name, const std::string& new_name) {
  std::string s = where(old_name, f.old_line) + ' ' + where(new_name, f.new_line) + ' ' + f.section;
  if (!f.place.empty()) s += ", " + f.place;
  s += ": ";
  switch (f.kind) {
    case compare::FindingKind::missing_in_new: return s + (f.place.empty() ? "section" : "row") + " not found in NEW";
    case compare::FindingKind::extra_in_new: return s + (f.place.empty() ? "section" : "row") + " only in NEW";
    case compare::FindingKind::unreadable:
      return s + "unreadable token '" + (f.old_line > 0 ? f.old_text : f.new_text) + "' skipped";
    default: return s + f.old_text + " vs " + f.new_text;
  }
}

int run_compare_command(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  ParsedCompare p = parse_compare_options(args);
  if (p.help) {
    out << compare_usage();
    return kEqual;
  }
  if (!p.error.empty()) {
    err << "dynalist compare: error: " << p.error << '\n' << compare_usage();
    return kTrouble;
  }
  std::string old_text, new_text;
  for (auto [path, text] : {std::pair{&p.old_path, &old_text}, std::pair{&p.new_path, &new_text}}) {
    if (const std::string reason = read_listing_text(*path, *text); !reason.empty()) {
      err << *path << ": error: cannot read the listing: " << reason << '\n';
      return kTrouble;
    }
  }
  const compare::Result r = compare::compare_listings(old_text, new_text, p.options);
  const compare::Summary& s = r.summary;
  if (p.json) {
    nlohmann::json findings = nlohmann::json::array();
    for (const auto& f : r.findings)
      findings.push_back({{"kind", kind_name(f.kind)}, {"old_line", f.old_line}, {"new_line", f.new_line},
                          {"section", f.section}, {"place", f.place}, {"old", f.old_text}, {"new", f.new_text}});
    nlohmann::json j = {{"old", p.old_path}, {"new", p.new_path}, {"equal", r.equal()}, {"findings", findings},
                        {"summary",
                         {{"compared", s.compared}, {"equal", s.equal}, {"different", s.different},
                          {"text_differences", s.text_differences}, {"unmatched_sections", s.unmatched_sections},
                          {"unmatched_rows", s.unmatched_rows}, {"extra_sections", s.extra_sections},
                          {"extra_rows", s.extra_rows}, {"unreadable", s.unreadable}}}};
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  } else {
    for (const auto& f : r.findings) out << format_finding(f, p.old_path, p.new_path) << '\n';
    out << s.compared << " numbers compared: " << s.equal << " equal, " << s.different << " different; "
        << s.text_differences << " text differences; " << s.unmatched_sections << " OLD sections and "
        << s.unmatched_rows << " OLD rows not found in NEW";
    if (p.options.complete) out << "; " << s.extra_sections << " sections and " << s.extra_rows << " rows only in NEW";
    out << "; " << s.unreadable << " unreadable tokens skipped\n";
  }
  return r.equal() ? kEqual : kDiffers;
}

}  // namespace dynalist::cli
