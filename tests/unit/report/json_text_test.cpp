// write_json_text must give nlohmann::json::dump's bytes for every kind of value and every
// indentation: random documents are compared with dump itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dynalist/report/json_text.hpp"
#include "support/build_kind.hpp"

namespace dynalist::report {
namespace {

using Json = nlohmann::json;

std::string dumped(const Json& j, int indent) { return j.dump(indent, ' ', false, Json::error_handler_t::replace); }

// What a writer hands its sink, joined; pieces counts the sink's calls.
template <class Write>
std::string joined(Write write, std::size_t* pieces = nullptr) {
  std::string text;
  std::size_t count = 0;
  write([&](std::string_view piece) {
    EXPECT_FALSE(piece.empty());
    text.append(piece);
    ++count;
  });
  if (pieces) *pieces = count;
  return text;
}

std::string written(const Json& j, int indent, std::size_t* pieces = nullptr, unsigned depth = 0) {
  return joined([&](const JsonSink& sink) { write_json_text(j, indent, sink, depth); }, pieces);
}

// Keys and strings: plain ASCII, escapes, control characters, UTF-8 and invalid bytes.
std::string random_string(std::mt19937& rng) {
  static const std::vector<std::string> parts = {"a", "Z9", " ", "\"", "\\", "\n", "\t", "\x01", "\x1f", "\x7f",
                                                 "\xC3\xA9", "\xE2\x82\xAC", "\xC9", "\xFF", "\xE2\x82", "/"};
  std::uniform_int_distribution<std::size_t> length(0, 5), pick(0, parts.size() - 1);
  std::string s;
  for (std::size_t n = length(rng); n > 0; --n) s += parts[pick(rng)];
  return s;
}

double random_double(std::mt19937& rng) {
  static const std::vector<double> special = {0.0, -0.0, 1.0, -1.0, 0.1, 1e-300, 4.9e-324, 1e21, 1e22, 123456789012345678.0,
                                              1.7976931348623157e308, std::numeric_limits<double>::quiet_NaN(),
                                              std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  std::uniform_int_distribution<int> kind(0, 3);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  std::normal_distribution<double> normal;
  std::uniform_int_distribution<int> exponent(-320, 308);
  switch (kind(rng)) {
    case 0: return special[pick(rng)];
    case 1: return normal(rng);
    default: return normal(rng) * std::pow(10.0, exponent(rng));
  }
}

Json random_value(std::mt19937& rng, int depth) {
  std::uniform_int_distribution<int> kind(0, depth > 0 ? 9 : 6);
  std::uniform_int_distribution<int> size(0, 4);
  switch (kind(rng)) {
    case 0: return nullptr;
    case 1: return rng() % 2 == 0;
    case 2: return static_cast<std::int64_t>(rng()) - (std::int64_t{1} << 31);
    case 3: return rng() % 2 ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
    case 4: return std::numeric_limits<std::uint64_t>::max() - rng() % 3;
    case 5: return random_double(rng);
    case 6: return random_string(rng);
    case 7: {
      Json::binary_t b;
      for (int n = size(rng); n > 0; --n) b.push_back(static_cast<std::uint8_t>(rng()));
      if (rng() % 2) b.set_subtype(rng() % 256);
      return Json::binary(std::move(b));
    }
    case 8: {
      Json a = Json::array();
      for (int n = size(rng); n > 0; --n) a.push_back(random_value(rng, depth - 1));
      return a;
    }
    default: {
      Json o = Json::object();
      for (int n = size(rng); n > 0; --n) o[random_string(rng)] = random_value(rng, depth - 1);
      return o;
    }
  }
}

TEST(JsonText, RandomDocumentsAreTheBytesDumpWrites) {
  std::mt19937 rng(20);
  const int trials = testing::kSanitizedBuild ? 300 : 3000;
  for (int trial = 0; trial < trials; ++trial) {
    const Json j = random_value(rng, 4);
    for (int indent : {-1, 0, 1, 2, 4}) ASSERT_EQ(written(j, indent), dumped(j, indent)) << "trial " << trial << " indent " << indent;
  }
}

TEST(JsonText, EmptyContainersAndScalarsAtTheTop) {
  for (const Json& j : {Json::array(), Json::object(), Json(nullptr), Json(2.5), Json("x"), Json::array({Json::array()}),
                        Json::object({{"k", Json::object()}})})
    for (int indent : {-1, 0, 2}) EXPECT_EQ(written(j, indent), dumped(j, indent)) << dumped(j, -1);
}

TEST(JsonText, ALargeDocumentComesInPiecesThatJoinToDump) {
  // A mode table like a long train's: 40 vectors of 300 complex pairs, about 1 MB of text.
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  Json vectors = Json::array();
  for (int k = 0; k < 40; ++k) {
    Json v = Json::array();
    for (int i = 0; i < 300; ++i) v.push_back({normal(rng), normal(rng)});
    vectors.push_back(v);
  }
  const Json j = {{"cases", Json::array({{{"u_eigenvectors", vectors}, {"title", "CAF\xC9"}}})}};
  std::size_t pieces = 0;
  const std::string text = written(j, 2, &pieces);
  EXPECT_EQ(text, dumped(j, 2));
  EXPECT_GT(pieces, 10u);
}

// Columns of random complex numbers (NaN and infinities among them, written null), some empty.
std::vector<CVec> random_columns(std::mt19937& rng, int count, int max_rows) {
  std::uniform_int_distribution<int> rows(0, max_rows);
  std::vector<CVec> columns;
  for (int k = 0; k < count; ++k) {
    CVec v(rows(rng));
    for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = cplx(random_double(rng), random_double(rng));
    columns.push_back(v);
  }
  return columns;
}

Json tree_of(const std::vector<CVec>& columns) {
  Json all = Json::array();
  for (const CVec& v : columns) {
    Json column = Json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) column.push_back({v(i).real(), v(i).imag()});
    all.push_back(column);
  }
  return all;
}

std::string columns_text(const std::vector<CVec>& columns, int indent, unsigned depth, std::size_t* pieces = nullptr) {
  const auto column = [&](Eigen::Index k) { return columns[static_cast<std::size_t>(k)]; };
  return joined(
      [&](const JsonSink& sink) {
        write_complex_columns(static_cast<Eigen::Index>(columns.size()), column, indent, sink, depth);
      },
      pieces);
}

TEST(JsonText, ComplexColumnsAreTheTextOfTheirTree) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    const std::vector<CVec> columns = random_columns(rng, trial % 4, 5);
    const Json tree = tree_of(columns);
    for (int indent : {-1, 0, 2, 4})
      for (unsigned depth : {0U, 1U, 3U})
        ASSERT_EQ(columns_text(columns, indent, depth), written(tree, indent, nullptr, depth))
            << "trial " << trial << " indent " << indent << " depth " << depth;
  }
  EXPECT_EQ(columns_text({}, 2, 1), "[]");
  EXPECT_EQ(columns_text({CVec()}, -1, 0), "[[]]");
  EXPECT_EQ(columns_text({CVec::Constant(1, cplx(1.0, -0.0))}, -1, 0), "[[[1.0,-0.0]]]");
}

TEST(JsonText, ManyComplexColumnsComeInPieces) {
  std::mt19937 rng(23);
  const std::vector<CVec> columns = random_columns(rng, 40, 300);
  std::size_t pieces = 0;
  EXPECT_EQ(columns_text(columns, 2, 2, &pieces), written(tree_of(columns), 2, nullptr, 2));
  EXPECT_GT(pieces, 5u);
}

// An object whose members are partly written as text: the text of the whole tree, the members in
// key order wherever the text members fall among the others.
TEST(JsonText, TextMembersFallInKeyOrder) {
  std::mt19937 rng(24);
  for (int trial = 0; trial < 300; ++trial) {
    Json whole = Json::object();
    for (int n = static_cast<int>(rng() % 6); n > 0; --n) whole[random_string(rng)] = random_value(rng, 2);
    JsonObject object;
    for (const auto& [key, value] : whole.items()) {
      if (rng() % 2) {
        object.tree[key] = value;
      } else {
        object.text.push_back({key, [value = Json(value)](const JsonSink& sink, int indent, unsigned depth) {
                                 write_json_text(value, indent, sink, depth);
                               }});
      }
    }
    std::shuffle(object.text.begin(), object.text.end(), rng);
    for (int indent : {-1, 0, 2})
      for (unsigned depth : {0U, 2U}) {
        const std::string text = joined([&](const JsonSink& sink) { write_json_text(object, indent, sink, depth); });
        ASSERT_EQ(text, written(whole, indent, nullptr, depth)) << "trial " << trial << " indent " << indent;
      }
  }
}

TEST(JsonText, AKeyGivenTwiceOrATreeThatIsNoObjectIsRefused) {
  const auto write = [](const JsonObject& object) {
    joined([&](const JsonSink& sink) { write_json_text(object, 2, sink); });
  };
  JsonObject twice;
  twice.tree["a"] = 1;
  twice.text.push_back({"a", [](const JsonSink& sink, int, unsigned) { sink("2"); }});
  EXPECT_THROW(write(twice), std::logic_error);
  EXPECT_THROW(write(JsonObject{Json::array(), {}}), std::logic_error);
}

}  // namespace
}  // namespace dynalist::report
