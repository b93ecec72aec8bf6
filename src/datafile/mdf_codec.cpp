// M.D.F. payload (docs/file-formats.md): what Segment 4 needs, for one
// component or a system.
#include <cstdint>

#include "byte_io.hpp"
#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"
#include "envelope.hpp"

namespace dynalist::datafile {

using detail::ByteReader;
using detail::ByteWriter;
using detail::dims;

namespace {

void expect_dims(ByteReader& r, const std::string& what, long rows, long cols, long want_rows, long want_cols) {
  if (rows != want_rows || cols != want_cols)
    r.fail(what + " is " + dims(rows, cols) + ", expected " + dims(want_rows, want_cols));
}

// Version 2: the near-defective blocks. Each is checked against NCOLT and
// NUNCOT, and no mode may belong to two blocks (Segment 4 replaces each mode's
// term exactly once).
void write_blocks(ByteWriter& w, const std::vector<solve::ModalBlock>& blocks) {
  w.size(blocks.size());
  for (const solve::ModalBlock& b : blocks) {
    w.size(b.modes.size());
    for (int k : b.modes) w.i32(k);
    w.cmatrix(b.matrix);
    w.cmatrix(b.u_basis);
    w.cmatrix(b.projection);
    w.f64(b.condition);
  }
}

// A dense complex matrix into `out` when the read keeps it, else only checked where it lies.
ByteReader::Shape dense(ByteReader& r, bool keep, CMat& out, const std::string& what) {
  if (!keep) return r.skip_cmatrix(what);
  out = r.cmatrix(what);
  return {static_cast<long>(out.rows()), static_cast<long>(out.cols())};
}

// keep = false: each block is checked and dropped (the read-back check of encode).
std::vector<solve::ModalBlock> read_blocks(ByteReader& r, long ncolt, long nu, bool keep) {
  const int count = r.count("block count");
  std::vector<char> taken(static_cast<std::size_t>(ncolt), 0);
  std::vector<solve::ModalBlock> blocks;
  for (int b = 0; b < count; ++b) {
    const std::string name = "block " + std::to_string(b + 1);
    solve::ModalBlock block;
    const int m = r.count("block size");
    if (m == 0 || m > ncolt)
      r.fail(name + " has " + std::to_string(m) + " modes, expected 1 to NCOLT = " + std::to_string(ncolt));
    for (int j = 0; j < m; ++j) {
      const int k = r.i32("block mode");
      if (k < 0 || k >= ncolt || (j > 0 && k <= block.modes.back()) || taken[static_cast<std::size_t>(k)])
        r.fail(name + " names mode " + std::to_string(k + 1) + " out of order, twice or outside 1.." +
               std::to_string(ncolt));
      taken[static_cast<std::size_t>(k)] = 1;
      block.modes.push_back(k);
    }
    const auto matrix = [&](const std::string& what, CMat& out, long rows, long cols) {
      const ByteReader::Shape s = dense(r, keep, out, what);
      expect_dims(r, what, s.rows, s.cols, rows, cols);
    };
    matrix(name + " matrix", block.matrix, m, m);
    matrix(name + " u-basis", block.u_basis, nu, m);
    matrix(name + " projection", block.projection, m, nu);
    block.condition = r.f64("block condition");
    if (keep) blocks.push_back(std::move(block));
  }
  return blocks;
}

// The sealed M.D.F. bytes, the payload written in place after the header.
std::vector<unsigned char> sealed(const solve::ModalData& mdf) {
  ByteWriter w;
  // Reserved at once rather than grown by doubling (a doubling would hold twice the payload): the
  // dense matrices are nearly all of it, 16 bytes a complex entry; a sparse entry is 16 bytes too,
  // a block's mode number 4, and 4096 bytes more hold the title, the names and the sizes.
  std::size_t bytes = 16 * static_cast<std::size_t>(mdf.eigenvalues.size() + mdf.u_vectors.size() +
                                                    mdf.force_projection.size());
  for (const solve::ModalBlock& b : mdf.blocks)
    bytes += 16 * static_cast<std::size_t>(b.matrix.size() + b.u_basis.size() + b.projection.size()) +
             4 * b.modes.size() + 64;
  for (const SpMat* m : {&mdf.phi, &mdf.beta, &mdf.mass, &mdf.damping, &mdf.stiffness})
    bytes += 16 * static_cast<std::size_t>(m->nonZeros());
  w.reserve(header_size + bytes + 4096 + trailer_size);
  detail::begin_sealed(w, detail::FileKind::mdf);
  w.boolean(mdf.system);
  w.string(mdf.title);
  w.doubles(mdf.component_names);
  w.i32(mdf.nu);
  w.cvector(mdf.eigenvalues);
  w.cmatrix(mdf.u_vectors);
  w.cmatrix(mdf.force_projection);
  w.boolean(mdf.truncated);
  w.sparse(mdf.phi);
  w.sparse(mdf.beta);
  w.sparse(mdf.mass);
  w.sparse(mdf.damping);
  w.sparse(mdf.stiffness);
  write_blocks(w, mdf.blocks);
  detail::finish_sealed(w);
  return std::move(w.bytes());
}

// Every check decode_mdf makes. keep = false is encode's read-back check: the dense matrices are
// checked where they lie in the file's bytes, so the check holds no second copy of the modal data.
solve::ModalData decode(const std::vector<unsigned char>& bytes, const std::string& file_label, bool keep) {
  const detail::PayloadView payload = detail::open_sealed(bytes, detail::FileKind::mdf, file_label);
  ByteReader r(payload.data, payload.size, file_label);
  solve::ModalData d;
  d.system = r.boolean("system flag");
  d.title = r.string("title");
  d.component_names = r.doubles("component names");
  d.nu = r.count("NUNCOT");
  d.eigenvalues = r.cvector("eigenvalues");
  const long ncolt = d.eigenvalues.size();
  const ByteReader::Shape u = dense(r, keep, d.u_vectors, "u-vectors");
  expect_dims(r, "the u-vector matrix", u.rows, u.cols, d.nu, ncolt);
  const ByteReader::Shape p = dense(r, keep, d.force_projection, "force projection");
  expect_dims(r, "the force projection", p.rows, p.cols, ncolt, d.nu);
  d.truncated = r.boolean("truncation flag");
  // The assembled-system block is either absent (all 0 x 0) or consistent
  // throughout; each shape is checked before its entries are read.
  const ByteReader::SparseShape phi = r.sparse_shape("PHI");
  const bool absent = phi.rows == 0 && phi.cols == 0;
  const long nctots = phi.cols;
  if (!absent) expect_dims(r, "PHI", phi.rows, phi.cols, d.nu, nctots);
  d.phi = r.sparse_entries(phi, "PHI");
  const ByteReader::SparseShape beta = r.sparse_shape("beta");
  expect_dims(r, "beta", beta.rows, beta.cols, nctots, absent ? 0 : beta.cols);
  d.beta = r.sparse_entries(beta, "beta");
  const char* names[3] = {"the mass matrix", "the damping matrix", "the stiffness matrix"};
  SpMat* targets[3] = {&d.mass, &d.damping, &d.stiffness};
  for (int k = 0; k < 3; ++k) {
    const ByteReader::SparseShape s = r.sparse_shape(names[k]);
    expect_dims(r, names[k], s.rows, s.cols, nctots, nctots);
    *targets[k] = r.sparse_entries(s, names[k]);
  }
  if (payload.version >= 2) d.blocks = read_blocks(r, ncolt, d.nu, keep);
  if (r.remaining() != 0)
    r.fail(std::to_string(r.remaining()) + " unexplained bytes after the " +
           (payload.version >= 2 ? "near-defective blocks" : "stiffness matrix"));
  return d;
}

}  // namespace

std::vector<unsigned char> encode(const solve::ModalData& mdf) {
  std::vector<unsigned char> bytes = sealed(mdf);
  try {
    (void)decode(bytes, "M.D.F.", false);
  } catch (const DataFileError& e) {
    throw DataFileError("M.D.F.", std::string("cannot write: ") + e.what());
  }
  return bytes;
}

solve::ModalData decode_mdf(const std::vector<unsigned char>& bytes, const std::string& file_label) {
  return decode(bytes, file_label, true);
}

}  // namespace dynalist::datafile
