// The values one namelist group ended up with, each element remembering the card it came from.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dynalist/core/linalg.hpp"
#include "dynalist/core/location.hpp"
#include "dynalist/deck/variables.hpp"

namespace dynalist::deck {

struct Element {
  double value = 0.0;  // integers are stored exactly as doubles
  SourceLoc loc;       // where this element was assigned (last assignment wins)
};

struct ArrayValue {
  const VarSpec* spec = nullptr;
  long leading = 1;  // resolved leading dimension used for sequential fill (2-D only)
  // (i, j) 1-based; j = 1 for vectors, (1,1) for scalars. Only assigned elements are held.
  std::map<std::pair<long, long>, Element> elements;
  SourceLoc first;   // first assignment of the variable in the group
};

class GroupValues {
 public:
  GroupValues() = default;
  GroupValues(std::string group, SourceLoc loc) : group_(std::move(group)), loc_(std::move(loc)) {}

  const std::string& group() const { return group_; }
  const SourceLoc& loc() const { return loc_; }  // the `$NAME` token

  bool has(const std::string& name) const;  // assigned at least once in this group
  // Scalars (or element (i) of a vector); the table default when unassigned.
  double real(const std::string& name, long i = 1, long j = 1) const;
  long integer(const std::string& name, long i = 1, long j = 1) const;
  // Dense copies of the requested size; unassigned elements take the default.
  Vec vector(const std::string& name, long n) const;
  Mat matrix(const std::string& name, long rows, long cols) const;
  // The same values as matrix(), sparse: O(assigned elements) when the default is 0 (zeros dropped).
  SpMat sparse_matrix(const std::string& name, long rows, long cols) const;
  // Where an element (or the variable, or the group) was given, for error messages.
  SourceLoc loc_of(const std::string& name, long i = 1, long j = 1) const;
  // Largest subscripts assigned: (max i, max j); (0,0) when unassigned.
  std::pair<long, long> extent(const std::string& name) const;
  // First assigned element outside rows x cols, if any (for "AMASS(5,1) beyond order 4").
  std::optional<std::pair<std::pair<long, long>, SourceLoc>> outside(const std::string& name, long rows,
                                                                     long cols) const;

  // Mutation (parser and START persistence).
  ArrayValue& array(const VarSpec& spec);
  const std::map<std::string, ArrayValue>& arrays() const { return vars_; }
  void merge_from(const GroupValues& later);  // later assignments overwrite

 private:
  std::string group_;
  SourceLoc loc_;
  std::map<std::string, ArrayValue> vars_;
};

}  // namespace dynalist::deck
