#pragma once
// Memory layout (stated once for the whole code):
//   structure of arrays, f[q * stride + cell], cell = lead + (z * sy + y) * sx + x over the
//   block including its ghost layer (x, y, z counted from the ghost cell), sx padded to whole
//   cache lines of doubles and the whole index space starting Block::lead cells in
//   (lbm/grid/Block.h, Block::index).
//   Steps run in place on one such array by the AA pattern; which slot and cell hold a
//   population between two steps is lbm/grid/PopulationView.h. A second array is
//   written only by a step whose input must be kept (Fluid::observeNextStep: output, coupling).
//   Bytes moved per fluid cell and in-place step: Q * sizeof(T) read and the same written back
//   to the same lines (D3Q19 double: 305 B with the 1-byte cell flag); a step into the second
//   array adds Q * sizeof(T) for the write-allocate of its lines (457 B). Fluid::bytesPerCellUpdate
//   adds the per-cell state of the enabled physics (docs/performance.md).
//   The distance between two directions (stride) is cellCount rounded up to a whole number of
//   64-byte lines, so that cell i of every direction sits at the same offset in its cache line.
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

#include <sys/mman.h>

#include "lbm/grid/Block.h"

namespace ballast::lbm {

template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < hugeThreshold) return static_cast<T*>(::operator new(bytes, std::align_val_t(64)));
    void* p = ::operator new(bytes, std::align_val_t(hugePage));
    madvise(p, (bytes + hugePage - 1) / hugePage * hugePage, MADV_HUGEPAGE);
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    ::operator delete(p, std::align_val_t(n * sizeof(T) < hugeThreshold ? 64 : hugePage));
  }
  static constexpr std::size_t hugePage = std::size_t(2) << 20, hugeThreshold = std::size_t(8) << 20;
  bool operator==(const AlignedAllocator&) const { return true; }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

// Populations of one lattice of Q directions over one block. T is the storage precision.
template <class L, class T = double>
class PdfField {
 public:
  static constexpr std::size_t lineValues = 64 / sizeof(T);

  explicit PdfField(const Block& b)
      : cells_(b.cellCount()),
        stride_((cells_ + lineValues - 1) / lineValues * lineValues),
        data_(std::size_t(L::Q) * stride_, T(0)) {}
  T& operator()(int q, std::size_t cell) { return data_[std::size_t(q) * stride_ + cell]; }
  T operator()(int q, std::size_t cell) const { return data_[std::size_t(q) * stride_ + cell]; }
  T* direction(int q) { return data_.data() + std::size_t(q) * stride_; }
  const T* direction(int q) const { return data_.data() + std::size_t(q) * stride_; }
  std::size_t cells() const { return cells_; }
  std::size_t stride() const { return stride_; }  // values from one direction to the next (>= cells())
  AlignedVector<T>& raw() { return data_; }
  const AlignedVector<T>& raw() const { return data_; }

 private:
  std::size_t cells_;
  std::size_t stride_;
  AlignedVector<T> data_;
};

}  // namespace ballast::lbm
