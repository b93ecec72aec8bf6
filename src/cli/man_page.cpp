#include "dynalist/cli/man_page.hpp"

#include "dynalist/cli/options.hpp"
#include "dynalist/cli/sweep.hpp"
#include "dynalist/cli/train_deck_command.hpp"

namespace dynalist::cli {
namespace {

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    lines.push_back(text.substr(0, end));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return s;
}

// A usage text as a roff paragraph per line: the lines stay as the terminal shows them.
std::string verbatim(std::string_view text) {
  std::string page = ".nf\n";
  for (std::string_view line : lines_of(text)) page += roff_escape(line) + "\n";
  return page + ".fi\n";
}

}  // namespace

std::vector<HelpOption> help_options(std::string_view help) {
  std::vector<HelpOption> options;
  bool in_options = false;
  std::size_t text_column = 0;
  for (std::string_view line : lines_of(help)) {
    if (line == "options:") {
      in_options = true;
      continue;
    }
    if (!in_options) continue;
    if (line.empty()) break;  // the list ends at the first blank line
    if (line.substr(0, 3) == "  -") {
      const std::size_t gap = line.find("  ", 2);
      HelpOption o;
      if (gap == std::string_view::npos) {
        o.term = std::string(trimmed(line));
        text_column = 0;
      } else {
        o.term = std::string(trimmed(line.substr(0, gap)));
        text_column = line.find_first_not_of(' ', gap);
        o.text = std::string(trimmed(line.substr(text_column)));
      }
      options.push_back(std::move(o));
    } else if (!options.empty() && text_column > 0 && line.size() > text_column &&
               line.find_first_not_of(' ') == text_column) {
      std::string& text = options.back().text;
      text += (text.empty() ? "" : " ") + std::string(trimmed(line));
    } else {
      break;
    }
  }
  return options;
}

std::string roff_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\\') out += "\\e";
    else if (c == '-') out += "\\-";
    else out += c;
  }
  if (!out.empty() && (out.front() == '.' || out.front() == '\'')) out.insert(0, "\\&");
  return out;
}

std::string man_page(std::string_view doc_dir) {
  std::string version = version_text();
  while (!version.empty() && version.back() == '\n') version.pop_back();
  std::string page;
  page += ".TH DYNALIST 1 \"\" \"" + roff_escape(version) + "\" \"User Commands\"\n";
  page += ".SH NAME\ndynalist \\- stability and dynamic response of linear rail vehicle systems "
          "(DYNALIST II, FRA 1976)\n";
  page += ".SH SYNOPSIS\n.B dynalist\n[\\fIoptions\\fR] \\fIDECK\\fR\n.br\n"
          ".B dynalist sweep\n[\\fIsweep options\\fR] \\fIDECK\\fR\n.br\n"
          ".B dynalist train\\-deck\n\\-\\-cars \\fIN\\fR [\\fIoptions\\fR]\n";
  page += ".SH DESCRIPTION\n"
          "Runs a DYNALIST II card deck unchanged: Segment 1 (component models and complex modes), "
          "Segment 2 (editing the component data file), Segment 3 (complex mode synthesis of the "
          "system) and Segment 4 (frequency, random, sine and periodic response), as its stacked "
          "cases say. The listing follows Appendix C of the 1976 manual; plots go to PDF or PNG.\n";
  page += ".SH OPTIONS\n";
  for (const HelpOption& o : help_options(usage_text()))
    page += ".TP\n.B " + roff_escape(o.term) + "\n" + roff_escape(o.text) + "\n";
  page += ".SH SWEEP\n" + verbatim(sweep_usage());
  page += ".SH TRAIN DECKS\n" + verbatim(train_deck_usage());
  page += ".SH EXIT STATUS\n"
          ".TP\n.B 0\nsuccess\n.TP\n.B 1\ninput error (the deck or the command line)\n"
          ".TP\n.B 2\ndata-file error (TAPE10, TAPE11, TAPE12 or an output file)\n"
          ".TP\n.B 3\nnumerical failure\n";
  page += ".SH FILES\n"
          ".TP\n.I TAPE10, TAPE11\ncomponent data files, in the \\-\\-tapes folder\n"
          ".TP\n.I TAPE12\nmodal data file, in the \\-\\-tapes folder\n";
  page += ".SH SEE ALSO\n"
          "The user guide (README.md), the file formats, the diagnostics and the theory "
          "(docs/*.md) in\n.I " + roff_escape(doc_dir) + "\nunder the installation prefix (such as /usr or /usr/local).\n";
  return page;
}

}  // namespace dynalist::cli
