// The dynalist(1) manual page, in roff, built from the option text that --help prints (so the
// two cannot disagree); written at build time by app/man_page.cpp.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace dynalist::cli {

// One option of a --help text: "-o, --output FILE" and its description (continuation lines
// joined with single spaces).
struct HelpOption {
  std::string term;
  std::string text;
};
// The options listed under the "options:" heading of a help text: an option line starts with two
// spaces and '-', its description starts at the column after two or more spaces, and a line
// indented to that column continues it.
std::vector<HelpOption> help_options(std::string_view help);

// Text with roff's special characters escaped ('\', '-', a leading '.' or '\'').
std::string roff_escape(std::string_view text);

// The whole page: NAME, SYNOPSIS, DESCRIPTION, OPTIONS (from usage_text()), the sweep and
// train-deck commands (their own usage texts), EXIT STATUS, FILES and SEE ALSO (naming doc_dir,
// where the documentation is installed).
std::string man_page(std::string_view doc_dir);

}  // namespace dynalist::cli
