// Option values on the command lines of dynalist, `dynalist sweep` and `dynalist train-deck`:
// "--opt VALUE" or "--opt=VALUE", and numbers that must be written whole ("1e6", not "1e6x").
// Internal to the cli stage.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace dynalist::cli::detail {

// The value of args[i] (after its '=', or the next argument, advancing i). Without one: false and
// error = "option NAME needs a value".
bool take_value(const std::vector<std::string>& args, std::size_t& i, const std::string& name, std::string& value,
                std::string& error);

// args[i]'s option name: the part before '=' of "--opt=value", else all of it.
std::string option_name(const std::string& arg);

// A finite number, the whole string.
bool parse_number(const std::string& text, double& out);

// A whole number in [min, max], the whole string (written as an integer or as 1e6).
bool parse_whole(const std::string& text, double min, double max, long& out);

}  // namespace dynalist::cli::detail
