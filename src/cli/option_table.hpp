// The command lines of dynalist, `dynalist sweep` and `dynalist train-deck`, described by tables:
// one OptionSpec per option, applied by one loop (parse_command_line). Values are written
// "--opt VALUE" or "--opt=VALUE"; numbers must be the whole argument ("1e6", not "1e6x").
// Adding an option is one table entry, e.g. flag({"--quiet"}, o.quiet).
// Internal to the cli stage.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace dynalist::cli::detail {

struct OptionSpec {
  std::vector<std::string> names;  // its spellings ("--output", "-o"); messages use the first
  bool takes_value = false;        // a flag is matched exactly ("--check=1" is unknown)
  // Stores the value ("" for a flag); returns a usage error, or "" when the value is good.
  // `name` is the spelling messages use.
  std::function<std::string(const std::string& name, const std::string& value)> set;
};

OptionSpec flag(std::vector<std::string> names, bool& target, bool value = true);
OptionSpec text(std::vector<std::string> names, std::string& target);
// A finite number: "NAME needs a number, not 'V'".
OptionSpec number(std::vector<std::string> names, double& target);
// A whole number in [min, max] (written as an integer or as 1e6): "NAME needs a WHAT, not 'V'".
OptionSpec whole_number(std::vector<std::string> names, double min, double max, std::string what,
                        std::function<void(long)> store);
template <class T>
OptionSpec whole(std::vector<std::string> names, T& target, double min, double max, std::string what) {
  return whole_number(std::move(names), min, max, std::move(what), [&target](long n) { target = static_cast<T>(n); });
}
// One of the listed words: "NAME must be 'a' or 'b', not 'V'".
template <class T>
OptionSpec choice(std::vector<std::string> names, T& target, std::vector<std::pair<std::string, T>> words) {
  return {std::move(names), true, [&target, words = std::move(words)](const std::string& name, const std::string& v) {
            for (const auto& [word, value] : words)
              if (v == word) {
                target = value;
                return std::string();
              }
            std::string list;
            for (std::size_t k = 0; k < words.size(); ++k)
              list += (k == 0 ? "" : k + 1 == words.size() ? " or " : ", ") + ("'" + words[k].first + "'");
            return name + " must be " + list + ", not '" + v + "'";
          }};
}

struct CommandSyntax {
  std::vector<OptionSpec> options;
  // An argument that is not an option (the deck): "" or a usage error.
  std::function<std::string(const std::string& arg)> positional;
  // The usage error for an argument that starts with '-' and that no entry names.
  std::function<std::string(const std::string& arg)> unknown;
};

// Applies the table to args in order; returns the first usage error, or "". A value option
// without a value: "option NAME needs a value".
std::string parse_command_line(const std::vector<std::string>& args, const CommandSyntax& syntax);

// A finite number, the whole string.
bool parse_number(const std::string& text, double& out);

// A whole number in [min, max], the whole string (written as an integer or as 1e6).
bool parse_whole(const std::string& text, double min, double max, long& out);

}  // namespace dynalist::cli::detail
