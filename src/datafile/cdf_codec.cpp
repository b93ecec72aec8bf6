// C.D.F. payload (docs/file-formats.md): component count, then per component its model,
// its kept modes and their Segment 1 numbers.
#include <cstdint>
#include <set>

#include "byte_io.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"
#include "dynalist/model/component.hpp"
#include "envelope.hpp"

namespace dynalist::datafile {

using detail::ByteReader;
using detail::ByteWriter;
using detail::dims;

namespace {

void write_component(ByteWriter& w, const solve::ComponentData& c) {
  const model::ComponentModel& m = c.model;
  w.f64(m.name);
  w.i32(m.nu);
  w.i32(m.ncon);
  w.i32(m.nfree);
  w.matrix(m.mass);
  w.matrix(m.damping);
  w.matrix(m.stiffness);
  w.matrix(m.phi);
  w.size(m.updates.size());
  for (const auto& u : m.updates) {
    w.u8(static_cast<std::uint8_t>(u.matrix));
    w.i32(u.row);
    w.i32(u.col);
    w.f64(u.old_value);
    w.f64(u.new_value);
  }
  w.i32(c.modes_computed);
  w.cvector(c.modes.eigenvalues);
  w.cmatrix(c.modes.right);
  w.cmatrix(c.modes.left);
  w.size(c.mode_numbers.size());
  for (int k : c.mode_numbers) w.i32(k);
}

void expect_dims(ByteReader& r, const std::string& who, const char* what, long rows, long cols, long want_rows,
                 long want_cols) {
  if (rows != want_rows || cols != want_cols)
    r.fail(who + ": " + what + " is " + dims(rows, cols) + ", expected " + dims(want_rows, want_cols));
}

solve::ComponentData read_component(ByteReader& r, int index) {
  solve::ComponentData c;
  model::ComponentModel& m = c.model;
  std::string who = "component " + std::to_string(index);
  m.name = r.f64("component name");
  who += " (" + model::component_name(m.name) + ")";
  m.nu = r.count("NU");
  m.ncon = r.count("NCON");
  m.nfree = r.count("NFREE");
  const long n = static_cast<long>(m.ncon) + m.nfree;
  m.mass = r.matrix(who + " mass");
  expect_dims(r, who, "the mass matrix", m.mass.rows(), m.mass.cols(), n, n);
  m.damping = r.matrix(who + " damping");
  expect_dims(r, who, "the damping matrix", m.damping.rows(), m.damping.cols(), n, n);
  m.stiffness = r.matrix(who + " stiffness");
  expect_dims(r, who, "the stiffness matrix", m.stiffness.rows(), m.stiffness.cols(), n, n);
  m.phi = r.matrix(who + " PHI");
  expect_dims(r, who, "PHI", m.phi.rows(), m.phi.cols(), m.nu, n);

  const std::uint32_t updates = r.u32("update count");
  constexpr std::size_t update_size = 1 + 4 + 4 + 8 + 8;
  if (updates > r.remaining() / update_size)
    r.fail(who + ": update count " + std::to_string(updates) + " exceeds the remaining bytes");
  m.updates.resize(updates);
  for (auto& u : m.updates) {
    const std::uint8_t code = r.u8("update matrix");
    if (code != 'M' && code != 'C' && code != 'K' && code != 'P')
      r.fail(who + ": update names unknown matrix code " + std::to_string(code));
    u.matrix = static_cast<char>(code);
    u.row = r.i32("update row");
    u.col = r.i32("update column");
    const long rows = code == 'P' ? m.nu : n;
    if (u.row < 1 || u.row > rows || u.col < 1 || u.col > n)
      r.fail(who + ": update " + std::string(1, u.matrix) + "(" + std::to_string(u.row) + "," +
             std::to_string(u.col) + ") lies outside " + dims(rows, n));
    u.old_value = r.f64("update old value");
    u.new_value = r.f64("update new value");
  }

  c.modes_computed = r.count("modes computed");
  const long state = 2L * m.nfree;
  if (c.modes_computed > state)
    r.fail(who + ": " + std::to_string(c.modes_computed) + " modes computed but the free partition has only " +
           std::to_string(state) + " states");
  c.modes.eigenvalues = r.cvector(who + " eigenvalues");
  const long kept = c.modes.eigenvalues.size();
  if (kept > c.modes_computed)
    r.fail(who + ": " + std::to_string(kept) + " modes kept but only " + std::to_string(c.modes_computed) +
           " computed");
  c.modes.right = r.cmatrix(who + " right vectors");
  c.modes.left = r.cmatrix(who + " left vectors");
  // No modes kept may be stored as an empty 0 x 0 basis.
  const long want_rows = kept == 0 && c.modes.right.rows() == 0 ? 0 : state;
  expect_dims(r, who, "the right vectors", c.modes.right.rows(), c.modes.right.cols(), want_rows, kept);
  expect_dims(r, who, "the left vectors", c.modes.left.rows(), c.modes.left.cols(), want_rows, kept);

  const std::uint32_t numbers = r.u32("mode number count");
  if (numbers != static_cast<std::uint64_t>(kept))
    r.fail(who + ": " + std::to_string(numbers) + " mode numbers for " + std::to_string(kept) + " kept modes");
  std::set<int> seen;
  c.mode_numbers.resize(numbers);
  for (int& k : c.mode_numbers) {
    k = r.i32("mode number");
    if (k < 1 || k > c.modes_computed || !seen.insert(k).second)
      r.fail(who + ": mode number " + std::to_string(k) + " is repeated or outside 1.." +
             std::to_string(c.modes_computed));
  }
  return c;
}

}  // namespace

std::vector<unsigned char> encode(const ComponentDataFile& cdf) {
  ByteWriter w;
  w.size(cdf.components.size());
  for (const auto& c : cdf.components) write_component(w, c);
  std::vector<unsigned char> bytes = detail::seal(detail::FileKind::cdf, w.bytes());
  // Never write what cannot be read back: the reader's checks are the definition of valid.
  try {
    (void)decode_cdf(bytes, "C.D.F.");
  } catch (const DataFileError& e) {
    throw DataFileError("C.D.F.", std::string("cannot write: ") + e.what());
  }
  return bytes;
}

ComponentDataFile decode_cdf(const std::vector<unsigned char>& bytes, const std::string& file_label) {
  const detail::PayloadView payload = detail::open_sealed(bytes, detail::FileKind::cdf, file_label);
  ByteReader r(payload.data, payload.size, file_label);
  ComponentDataFile cdf;
  const std::uint32_t count = r.u32("component count");
  // The smallest component (all dimensions 0) still takes 84 bytes; refuse a count that cannot fit.
  constexpr std::size_t smallest_component = 8 + 3 * 4 + 4 * 8 + 4 + 4 + 4 + 2 * 8 + 4;
  if (count > r.remaining() / smallest_component)
    r.fail("component count " + std::to_string(count) + " exceeds what the file can hold");
  for (std::uint32_t i = 0; i < count; ++i) {
    cdf.components.push_back(read_component(r, static_cast<int>(i) + 1));
    const double name = cdf.components.back().model.name;
    for (std::uint32_t j = 0; j < i; ++j)
      if (model::same_name(cdf.components[j].model.name, name))
        r.fail("component name " + model::component_name(name) + " appears twice");
  }
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unexplained bytes after the last component");
  return cdf;
}

}  // namespace dynalist::datafile
