// Small C.D.F./M.D.F. contents built by hand, and bit-exact comparisons, for
// the datafile tests.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "dynalist/core/error.hpp"
#include "dynalist/datafile/format.hpp"

namespace dynalist::datafile::testing {

inline std::uint64_t bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// A constrained-only component (no modes) and one with 3 of its 4 complex modes
// kept.
inline ComponentDataFile sample_cdf() {
  ComponentDataFile cdf;
  {
    solve::ComponentData c;
    c.model.name = 1.0;
    c.model.nu = 2;
    c.model.ncon = 1;
    c.model.nfree = 0;
    c.model.mass = Mat::Constant(1, 1, 1.5);
    c.model.damping = Mat::Constant(1, 1, -0.0);  // the sign of zero must survive
    c.model.stiffness = Mat::Constant(1, 1, 3.0e6);
    c.model.phi = Mat(2, 1);
    c.model.phi << 1.0, -1.0;
    cdf.components.push_back(c);
  }
  {
    solve::ComponentData c;
    c.model.name = 2.0;
    c.model.nu = 3;
    c.model.ncon = 1;
    c.model.nfree = 2;
    c.model.mass = Mat(3, 3);
    c.model.mass << 200, 0, 1e-300, 0, 2000, 0, 0.1, 0, 7.25;
    c.model.damping = Mat(3, 3);
    c.model.damping << 1e3, -1e3, 0, -1e3, 1e3, 0, 0, 0, 4.9e-324;  // a denormal
    c.model.stiffness = Mat(3, 3);
    c.model.stiffness << 2.75e4, -2.75e4, 0, -2.75e4, 8e6, 3.3333333333333335, 0, 3.3333333333333335, 7e5;
    c.model.phi = Mat(3, 3);
    c.model.phi << 1, 0, 0, 0, 1, -5.0, 1, 0, 1.3333333333333333;
    c.model.updates.push_back({'K', 2, 2, 7e6, 8e6});
    c.model.updates.push_back({'P', 3, 3, 1.0, 1.3333333333333333});
    c.modes_computed = 4;
    c.modes.eigenvalues = CVec(3);
    c.modes.eigenvalues << cplx(-0.5, -12.25), cplx(-0.5, 12.25), cplx(-3.0, 0.0);
    c.modes.right = CMat(4, 3);
    c.modes.left = CMat(4, 3);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) {
        c.modes.right(i, j) = cplx(std::sin(1.0 + i + 4 * j), std::cos(2.0 * i - j));
        c.modes.left(i, j) = cplx(1.0 / (1 + i + j), -std::sqrt(2.0 + i * j));
      }
    c.mode_numbers = {1, 2, 4};
    cdf.components.push_back(c);
  }
  return cdf;
}

inline SpMat sparse_from(int rows, int cols, const std::vector<Eigen::Triplet<double>>& t) {
  SpMat m(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

// A two-component system: NUNCOT 3, NCTOTS 4, NINDEP 2, NCOLT 2.
inline solve::ModalData sample_mdf() {
  solve::ModalData d;
  d.system = true;
  d.title = "SAMPLE PROBLEM 1 - CAR ON TWO TRUCKS";
  d.component_names = {1.0, 2.0};
  d.nu = 3;
  d.eigenvalues = CVec(2);
  d.eigenvalues << cplx(-0.25, -6.5), cplx(-0.25, 6.5);
  d.u_vectors = CMat(3, 2);
  d.force_projection = CMat(2, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) {
      d.u_vectors(i, j) = cplx(0.1 * (i + 1), -0.2 * (j + 1));
      d.force_projection(j, i) = cplx(std::exp(-i - 0.5 * j), std::log(2.0 + i + j));
    }
  d.truncated = true;
  d.phi = sparse_from(3, 4, {{0, 0, 1.0}, {1, 1, 1.0}, {2, 1, -5.0}, {2, 3, 1.3333333333333333}});
  d.beta = sparse_from(4, 2, {{0, 0, 1.0}, {1, 0, 1.0}, {2, 1, 1.0}, {3, 1, 0.0}});  // an explicit zero
  d.mass = sparse_from(4, 4, {{0, 0, 1.5}, {1, 1, 200.0}, {2, 2, 2000.0}, {3, 3, 7.25}});
  d.damping = sparse_from(4, 4, {{1, 1, 1e3}, {1, 2, -1e3}, {2, 1, -1e3}, {2, 2, 1e3}});
  d.stiffness = sparse_from(4, 4, {{0, 0, 3e6}, {1, 1, 2.75e4}, {3, 3, -0.0}, {0, 3, 1e-310}});
  solve::ModalBlock block;  // both modes as one near-defective block
  block.modes = {0, 1};
  block.matrix = CMat(2, 2);
  block.matrix << cplx(-0.25, -6.5), cplx(1, 0), cplx(0, 0), cplx(-0.25, 6.5);
  block.u_basis = d.u_vectors * cplx(0.5, 0.25);
  block.projection = d.force_projection * cplx(-2, 1);
  block.condition = 1.25e11;
  d.blocks.push_back(block);
  return d;
}

inline void expect_bit_equal(const Mat& a, const Mat& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      EXPECT_EQ(bits(a(i, j)), bits(b(i, j))) << what << "(" << i << "," << j << ")";
}

inline void expect_bit_equal(const CMat& a, const CMat& b, const std::string& what) {
  expect_bit_equal(Mat(a.real()), Mat(b.real()), what + " real");
  expect_bit_equal(Mat(a.imag()), Mat(b.imag()), what + " imag");
}

inline void expect_bit_equal(const SpMat& a, const SpMat& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  ASSERT_EQ(a.nonZeros(), b.nonZeros()) << what;
  for (Eigen::Index j = 0; j < a.outerSize(); ++j) {
    SpMat::InnerIterator ia(a, j), ib(b, j);
    for (; ia && ib; ++ia, ++ib) {
      EXPECT_EQ(ia.row(), ib.row()) << what;
      EXPECT_EQ(bits(ia.value()), bits(ib.value())) << what << "(" << ia.row() << "," << j << ")";
    }
    EXPECT_FALSE(ia || ib) << what << " column " << j;
  }
}

inline void expect_bit_equal(const ComponentDataFile& a, const ComponentDataFile& b) {
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t k = 0; k < a.components.size(); ++k) {
    const auto &x = a.components[k], &y = b.components[k];
    const std::string c = "component " + std::to_string(k + 1) + " ";
    EXPECT_EQ(bits(x.model.name), bits(y.model.name));
    EXPECT_EQ(x.model.nu, y.model.nu);
    EXPECT_EQ(x.model.ncon, y.model.ncon);
    EXPECT_EQ(x.model.nfree, y.model.nfree);
    expect_bit_equal(x.model.mass, y.model.mass, c + "mass");
    expect_bit_equal(x.model.damping, y.model.damping, c + "damping");
    expect_bit_equal(x.model.stiffness, y.model.stiffness, c + "stiffness");
    expect_bit_equal(x.model.phi, y.model.phi, c + "phi");
    ASSERT_EQ(x.model.updates.size(), y.model.updates.size());
    for (std::size_t u = 0; u < x.model.updates.size(); ++u) {
      EXPECT_EQ(x.model.updates[u].matrix, y.model.updates[u].matrix);
      EXPECT_EQ(x.model.updates[u].row, y.model.updates[u].row);
      EXPECT_EQ(x.model.updates[u].col, y.model.updates[u].col);
      EXPECT_EQ(bits(x.model.updates[u].old_value), bits(y.model.updates[u].old_value));
      EXPECT_EQ(bits(x.model.updates[u].new_value), bits(y.model.updates[u].new_value));
    }
    expect_bit_equal(CMat(x.modes.eigenvalues), CMat(y.modes.eigenvalues), c + "eigenvalues");
    expect_bit_equal(x.modes.right, y.modes.right, c + "right");
    expect_bit_equal(x.modes.left, y.modes.left, c + "left");
    EXPECT_EQ(x.mode_numbers, y.mode_numbers);
    EXPECT_EQ(x.modes_computed, y.modes_computed);
  }
}

inline void expect_bit_equal(const solve::ModalData& a, const solve::ModalData& b) {
  EXPECT_EQ(a.system, b.system);
  EXPECT_EQ(a.title, b.title);
  ASSERT_EQ(a.component_names.size(), b.component_names.size());
  for (std::size_t i = 0; i < a.component_names.size(); ++i)
    EXPECT_EQ(bits(a.component_names[i]), bits(b.component_names[i]));
  EXPECT_EQ(a.nu, b.nu);
  expect_bit_equal(CMat(a.eigenvalues), CMat(b.eigenvalues), "eigenvalues");
  expect_bit_equal(a.u_vectors, b.u_vectors, "u_vectors");
  expect_bit_equal(a.force_projection, b.force_projection, "force_projection");
  EXPECT_EQ(a.truncated, b.truncated);
  expect_bit_equal(a.phi, b.phi, "phi");
  expect_bit_equal(a.beta, b.beta, "beta");
  expect_bit_equal(a.mass, b.mass, "mass");
  expect_bit_equal(a.damping, b.damping, "damping");
  expect_bit_equal(a.stiffness, b.stiffness, "stiffness");
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (std::size_t k = 0; k < a.blocks.size(); ++k) {
    EXPECT_EQ(a.blocks[k].modes, b.blocks[k].modes);
    expect_bit_equal(a.blocks[k].matrix, b.blocks[k].matrix, "block matrix");
    expect_bit_equal(a.blocks[k].u_basis, b.blocks[k].u_basis, "block u-basis");
    expect_bit_equal(a.blocks[k].projection, b.blocks[k].projection, "block projection");
    EXPECT_EQ(bits(a.blocks[k].condition), bits(b.blocks[k].condition));
  }
}

// Recompute the trailing CRC-32C so a deliberate payload edit passes the
// checksum and reaches the payload checks.
inline void reseal(std::vector<unsigned char>& bytes) {
  const std::size_t body = bytes.size() - trailer_size;
  const std::uint32_t crc = crc32c(bytes.data(), body);
  for (int i = 0; i < 4; ++i) bytes[body + static_cast<std::size_t>(i)] = static_cast<unsigned char>(crc >> (8 * i));
}

inline void put_u32(std::vector<unsigned char>& bytes, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<unsigned char>(v >> (8 * i));
}

// The reason of the DataFileError thrown by f, or "" when nothing was thrown.
template <class F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const DataFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace dynalist::datafile::testing
