// ResultsJson writes each case as it comes and the rest at the end: the file must be the bytes of
// the whole document's dump, for no case, one or several, nested and non-ASCII content; the
// cases kept for the CSV are the ones given; a failed write leaves the previous file and is
// reported at the end.
#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/cli/results_json.hpp"
#include "support/golden.hpp"
#include "support/temp_folder.hpp"

namespace dynalist::cli {
namespace {

using Json = nlohmann::json;

std::vector<Json> some_cases(int count) {
  std::vector<Json> cases;
  for (int k = 0; k < count; ++k)
    cases.push_back({{"case", k + 1},
                     {"title", "CAR \xC3\xA9 \"" + std::to_string(k) + "\"\n\xFF"},
                     {"modes", {{{"re", -0.5 * k}, {"im", 1e-300}, {"u", {1.0, -2.5e21, 0.1}}}, Json::object()}},
                     {"empty", Json::array()},
                     {"nested", {{"a", {{"b", {1, 2, {{"c", nullptr}}}}}}}}});
  return cases;
}

Json rest_of_document() {
  return {{"program", "dynalist"}, {"version", "0.1.0"}, {"deck", "t.dat"}, {"status", 0}, {"title", "T\xC9"},
          {"diagnostics", Json::array()}, {"plots", {"a.pdf"}}};
}

// What a run wrote before, as one dump of the whole document.
std::string whole_dump(const std::vector<Json>& cases) {
  Json doc = rest_of_document();
  doc["cases"] = Json(cases);
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

TEST(ResultsJson, WritesTheWholeDocumentsDumpCaseByCase) {
  dynalist::testing::TempFolder tmp("results-json");
  for (int count : {0, 1, 3}) {
    const std::string path = (tmp / ("r" + std::to_string(count) + ".json")).string();
    std::ostringstream unused;
    ResultsJson json(path, unused, count == 3);
    for (Json c : some_cases(count)) json.add(std::move(c));
    json.finish(rest_of_document());
    EXPECT_EQ(dynalist::testing::read_file(path), whole_dump(some_cases(count))) << count << " cases";
    EXPECT_EQ(json.kept(), count == 3 ? Json(some_cases(3)) : Json::array());
    EXPECT_TRUE(unused.str().empty());
  }
}

TEST(ResultsJson, StandardOutputGetsTheSameBytesAndNoJsonKeepsOnlyWhatIsAsked) {
  std::ostringstream out;
  ResultsJson json("-", out, false);
  for (Json c : some_cases(2)) json.add(std::move(c));
  json.finish(rest_of_document());
  EXPECT_EQ(out.str(), whole_dump(some_cases(2)));

  std::ostringstream none;
  ResultsJson csv_only("", none, true);
  for (Json c : some_cases(2)) csv_only.add(std::move(c));
  csv_only.finish(rest_of_document());
  EXPECT_TRUE(none.str().empty());
  EXPECT_EQ(csv_only.kept(), Json(some_cases(2)));
}

TEST(ResultsJson, AFailedWriteKeepsThePreviousFileAndIsReportedAtTheEnd) {
  dynalist::testing::TempFolder tmp("results-json");
  const std::string path = (tmp / "r.json").string();
  std::ofstream(path) << "previous\n";
  core::set_output_fault_for_testing([](std::string_view step, const std::string&) { return step == "write" ? ENOSPC : 0; });
  std::ostringstream unused;
  ResultsJson json(path, unused, true);
  // A case larger than the output's buffer, so that the first write reaches the disk.
  Json big = {{"u", std::vector<double>(200000, 1.25)}};
  json.add(std::move(big));
  json.add(Json{{"case", 2}});
  core::set_output_fault_for_testing({});
  EXPECT_THROW(json.finish(rest_of_document()), DataFileError);
  EXPECT_EQ(dynalist::testing::read_file(path), "previous\n");
  EXPECT_EQ(json.kept().size(), 2u);  // the CSV tables still have every case
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp.path()), {}), 1);  // no temporary left
}

TEST(ResultsJson, TheRestMustSortAfterTheCases) {
  std::ostringstream out;
  ResultsJson json("-", out, false);
  EXPECT_THROW(json.finish({{"aardvark", 1}}), std::logic_error);
  EXPECT_THROW(json.finish({{"cases", 1}}), std::logic_error);
}

}  // namespace
}  // namespace dynalist::cli
