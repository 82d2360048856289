// ovoid::EllipsoidColumns — ellipsoids in columns (a struct of arrays), for classify_batch.
//
// What each Ellipsoid stores (core/ellipsoid.h: centre, semi-axes, box half extents, R D and
// D^-1 R^T, 1/r) and its quaternion, copied into one column per double, ellipsoid i at index i of
// every column: the same doubles, so classify_batch on columns (core/classify_batch.h) answers what
// it answers on the Ellipsoids, while its vector stages load whole vectors of consecutive pairs.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

#include "core/ellipsoid.h"

namespace ovoid {

/// An allocator of storage aligned to `kAlign` bytes (C++17 aligned operator new), so that whole
/// vectors of the columns never straddle two cache lines.
template <class T, std::size_t kAlign>
struct AlignedAllocator {
  using value_type = T;
  template <class U>
  struct rebind {
    using other = AlignedAllocator<U, kAlign>;
  };
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U, kAlign>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(kAlign)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(kAlign)); }
  template <class U>
  bool operator==(const AlignedAllocator<U, kAlign>&) const {
    return true;
  }
  template <class U>
  bool operator!=(const AlignedAllocator<U, kAlign>&) const {
    return false;
  }
};

/// Ellipsoids in columns (a struct of arrays): the stored data the vector levels read (centre,
/// semi-axes, box half extents, R D and D^-1 R^T column-major, 1/r; core/ellipsoid.h) and the
/// quaternion, one column per double, ellipsoid i at index i of every column — so that a group of
/// consecutive pairs loads whole vectors instead of gathering each lane out of a 368-byte
/// Ellipsoid. Built once from Ellipsoids (a copy of what their constructor computed: the same
/// doubles, so the same answers); ellipsoid(i) rebuilds one (for the scalar escalation).
class EllipsoidColumns {
 public:
  /// Column numbers: centre x y z, semi-axes, box half extents, R D, D^-1 R^T (9 each, the
  /// Eigen matrices' column-major order), 1/r, quaternion w x y z, aspect ratio.
  enum Field : int {
    kCenter = 0,
    kRadii = 3,
    kBoxHalf = 6,
    kScaledAxes = 9,
    kInverseScaledAxes = 18,
    kInverseRadii = 27,
    kOrientation = 30,
    kAspect = 34,  ///< max_radius() / min_radius(), rounded (the centre-segment test's)
    kFields = 35,
  };
  EllipsoidColumns() = default;
  EllipsoidColumns(const Ellipsoid* e, std::size_t n);
  explicit EllipsoidColumns(const std::vector<Ellipsoid>& e);

  std::size_t size() const { return size_; }
  /// Columns are padded to a multiple of this many values (at least the widest vector's lanes).
  static constexpr std::size_t kPadding = 16;
  /// Column `field`: size() values, then padding (copies of the last) to a multiple of kPadding;
  /// every column starts on a 64-byte boundary (a cache line: a vector load of 8 doubles at a
  /// multiple of 8 pairs touches one line).
  const double* column(int field) const {
    return data_.data() + static_cast<std::size_t>(field) * padded_;
  }
  /// Ellipsoid i, constructed from its centre, quaternion and semi-axes (the same as the one
  /// the columns were copied from).
  Ellipsoid ellipsoid(std::size_t i) const;

 private:
  std::size_t size_ = 0, padded_ = 0;
  std::vector<double, AlignedAllocator<double, 64>> data_;
};

}  // namespace ovoid
