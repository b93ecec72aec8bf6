// Error kinds and exit statuses. Library code throws these; only the CLI prints and exits.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "dynalist/core/location.hpp"

namespace dynalist {

enum class ExitStatus : int {
  ok = 0,
  input_error = 1,        // the deck (or a command-line option) is wrong
  datafile_error = 2,     // a tape (C.D.F./M.D.F.) is missing, corrupt, foreign or cannot be written
  numerical_failure = 3,  // no result can be given (singular matrix, no convergence, ...)
};

// Bad input: always carries the deck location. what() is the bare message.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, const std::string& message) : std::runtime_error(message), loc_(std::move(loc)) {}
  const SourceLoc& loc() const { return loc_; }
  // "deck:12:7: error: message"; as in every formatted() and format(), a control character from
  // the deck or a file name (ESC, BEL, CR) is shown as \xHH, so that no message drives a terminal.
  std::string formatted() const;

 private:
  SourceLoc loc_;
};

// A data file problem: names the file.
class DataFileError : public std::runtime_error {
 public:
  DataFileError(std::string file, const std::string& message) : std::runtime_error(message), file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  std::string formatted() const;  // "TAPE10: error: message"

 private:
  std::string file_;
};

// A numerical failure: names the component or system it concerns.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string subject, const std::string& message) : std::runtime_error(message), subject_(std::move(subject)) {}
  const std::string& subject() const { return subject_; }
  std::string formatted() const;  // "component 1.00: error: message"

 private:
  std::string subject_;
};

// Warnings and notes collected while reading and solving; the CLI prints them to stderr.
struct Diagnostic {
  enum class Severity { note, warning };
  Severity severity = Severity::warning;
  SourceLoc loc;        // may be empty for non-deck diagnostics
  std::string subject;  // e.g. "component 2.00" when there is no deck location
  std::string message;
};

std::string format(const Diagnostic& d);  // "deck:3:1: warning: message"

class Diagnostics {
 public:
  void warn(SourceLoc loc, std::string message);
  void warn(std::string subject, std::string message);
  void note(SourceLoc loc, std::string message);
  const std::vector<Diagnostic>& items() const { return items_; }
  std::size_t warning_count() const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace dynalist
