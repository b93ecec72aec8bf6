// The run's JSON document (docs/json.md), written as the run goes: each case's object is written
// out when its segment hands it over and then freed, so that a long train's u-vectors are not held
// to the end of the run. The bytes are those of the whole document's dump (indent 2): "cases" is
// the document's first key (nlohmann's objects are sorted), so it can be written first.
#pragma once
#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

#include "dynalist/core/error.hpp"
#include "dynalist/core/output_file.hpp"
#include "dynalist/report/json_text.hpp"

namespace dynalist::cli {

class ResultsJson {
 public:
  // path: the --json target ("" for none, "-" for `out`); keep: the case objects are also kept,
  // for the CSV tables written at the end. Nothing is opened until the first case.
  ResultsJson(std::string path, std::ostream& out, bool keep);

  // Whether a case object is written or kept: without, a segment need not form one.
  bool wanted() const { return !path_.empty() || keep_; }
  // Writes the case (or, without a JSON, drops it), keeping its tree when asked (the CSV tables
  // read no text member). A failed write is held and thrown by finish(), so that the run goes on
  // as it did when the JSON came last.
  void add(report::JsonObject&& case_object);
  void add(nlohmann::json&& case_object) { add(report::JsonObject{std::move(case_object), {}}); }
  const nlohmann::json& kept() const { return kept_; }  // an array

  // Writes every key of `rest` but "cases" after the cases, then the final newline, and commits
  // the file. Throws DataFileError for a failed write, here or held from add().
  void finish(const nlohmann::json& rest);

 private:
  void open();
  void write(std::string_view piece);

  std::string path_;
  std::ostream& out_;
  bool keep_;
  nlohmann::json kept_ = nlohmann::json::array();
  std::optional<core::OutputFile> file_;
  bool opened_ = false;
  std::size_t count_ = 0;
  std::optional<DataFileError> failed_;
};

}  // namespace dynalist::cli
