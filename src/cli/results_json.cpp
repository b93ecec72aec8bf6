// The run's JSON document written case by case (include/dynalist/cli/results_json.hpp).
#include "dynalist/cli/results_json.hpp"

#include <stdexcept>
#include <utility>

#include "dynalist/cli/options.hpp"
#include "dynalist/report/json_text.hpp"

namespace dynalist::cli {

ResultsJson::ResultsJson(std::string path, std::ostream& out, bool keep)
    : path_(std::move(path)), out_(out), keep_(keep) {}

void ResultsJson::open() {
  opened_ = true;
  if (path_ != kStandardOutput) file_.emplace(path_);
  write("{\n  \"cases\": [");
}

void ResultsJson::write(std::string_view piece) {
  if (file_)
    file_->write(piece);
  else
    out_ << piece;
}

void ResultsJson::add(report::JsonObject&& case_object) {
  if (!path_.empty() && !failed_) {
    try {
      if (!opened_) open();
      write(count_ == 0 ? "\n    " : ",\n    ");
      // The case sits two levels in: in the document's object, in the cases array.
      report::write_json_text(case_object, 2, [this](std::string_view piece) { write(piece); }, 2);
    } catch (const DataFileError& e) {
      failed_ = e;
      file_.reset();  // its temporary goes; the previous JSON stays
    }
  }
  ++count_;
  if (keep_) kept_.push_back(std::move(case_object.tree));
}

void ResultsJson::finish(const nlohmann::json& rest) {
  if (path_.empty()) return;
  if (failed_) throw *failed_;
  if (!rest.is_object() || rest.empty() || rest.contains("cases") || rest.begin().key() < "cases")
    throw std::logic_error("ResultsJson::finish: the rest of the document must sort after \"cases\"");
  if (!opened_) open();
  write(count_ == 0 ? "]" : "\n  ]");
  // The rest's own text without its opening brace: ",\n  \"deck\": ...\n}".
  bool first = true;
  report::write_json_text(rest, 2, [&](std::string_view piece) {
    if (first) {
      write(",");
      piece.remove_prefix(1);
      first = false;
    }
    write(piece);
  });
  write("\n");
  if (file_) {
    file_->commit();
    file_.reset();
  } else {
    out_ << std::flush;  // the caller's standard output writer reports a failed write
  }
}

}  // namespace dynalist::cli
