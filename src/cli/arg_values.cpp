#include "arg_values.hpp"

#include <cmath>

namespace dynalist::cli::detail {

bool take_value(const std::vector<std::string>& args, std::size_t& i, const std::string& name, std::string& value,
                std::string& error) {
  const std::string& a = args[i];
  const auto eq = a.find('=');
  if (eq != std::string::npos) {
    value = a.substr(eq + 1);
    return true;
  }
  if (i + 1 >= args.size()) {
    error = "option " + name + " needs a value";
    return false;
  }
  value = args[++i];
  return true;
}

std::string option_name(const std::string& arg) {
  const auto eq = arg.find('=');
  return arg.rfind("--", 0) == 0 && eq != std::string::npos ? arg.substr(0, eq) : arg;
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
