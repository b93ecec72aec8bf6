#include "option_table.hpp"

#include <algorithm>
#include <cmath>

namespace dynalist::cli::detail {
namespace {

// args[i]'s option name: the part before '=' of "--opt=value", else all of it.
// std::find rather than string::find: GCC 12 reports a false stringop-overread on the inlined
// memchr of the latter.
std::string option_name(const std::string& arg) {
  if (arg.rfind("--", 0) != 0) return arg;
  return {arg.begin(), std::find(arg.begin(), arg.end(), '=')};
}

const OptionSpec* find(const std::vector<OptionSpec>& table, const std::string& name) {
  for (const auto& spec : table)
    for (const auto& n : spec.names)
      if (n == name) return &spec;
  return nullptr;
}

}  // namespace

OptionSpec flag(std::vector<std::string> names, bool& target, bool value) {
  return {std::move(names), false, [&target, value](const std::string&, const std::string&) {
            target = value;
            return std::string();
          }};
}

OptionSpec text(std::vector<std::string> names, std::string& target) {
  return {std::move(names), true, [&target](const std::string&, const std::string& v) {
            target = v;
            return std::string();
          }};
}

OptionSpec number(std::vector<std::string> names, double& target) {
  return {std::move(names), true, [&target](const std::string& name, const std::string& v) {
            return parse_number(v, target) ? std::string() : name + " needs a number, not '" + v + "'";
          }};
}

OptionSpec whole_number(std::vector<std::string> names, double min, double max, std::string what,
                        std::function<void(long)> store) {
  return {std::move(names), true,
          [min, max, what = std::move(what), store = std::move(store)](const std::string& name, const std::string& v) {
            long n = 0;
            if (!parse_whole(v, min, max, n)) return name + " needs a " + what + ", not '" + v + "'";
            store(n);
            return std::string();
          }};
}

std::string parse_command_line(const std::vector<std::string>& args, const CommandSyntax& syntax) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--") {  // the end of the options, as in every Unix tool: a deck named -x.dat follows
      for (++i; i < args.size(); ++i)
        if (std::string error = syntax.positional(args[i]); !error.empty()) return error;
      break;
    }
    if (arg.empty() || arg[0] != '-' || arg == "-") {
      if (std::string error = syntax.positional(arg); !error.empty()) return error;
      continue;
    }
    const std::string name = option_name(arg);
    const OptionSpec* spec = find(syntax.options, name);
    if (!spec || (!spec->takes_value && name != arg)) return syntax.unknown(arg);
    const std::string& shown = spec->names.front();
    std::string value;
    if (spec->takes_value) {
      if (name != arg) {
        value = arg.substr(name.size() + 1);
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        return "option " + shown + " needs a value";
      }
    }
    if (std::string error = spec->set(shown, value); !error.empty()) return error;
  }
  return {};
}

bool parse_number(const std::string& text, double& out) {
  try {
    std::size_t used = 0;
    out = std::stod(text, &used);
    return used == text.size() && std::isfinite(out);
  } catch (...) {  // std::invalid_argument, std::out_of_range
    return false;
  }
}

bool parse_whole(const std::string& text, double min, double max, long& out) {
  double d = 0;
  if (!parse_number(text, d) || d != std::trunc(d) || d < min || d > max) return false;
  out = static_cast<long>(d);
  return true;
}

}  // namespace dynalist::cli::detail
