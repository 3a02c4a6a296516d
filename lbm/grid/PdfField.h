#pragma once
// Memory layout (stated once for the whole code):
//   structure of arrays, f[q * cellCount + cell], cell = (z * sy + y) * sx + x over the block
//   including its ghost layer. Two such arrays (source and destination) are kept and swapped
//   after every fused stream-collide step ("two-lattice" A/B scheme, pull streaming).
//   Bytes moved per fluid cell and step: Q * sizeof(T) read + Q * sizeof(T) written
//   (D3Q19 double: 304 B; plus the 1-byte cell flag, and 8 B shear-rate state with a
//   power-law fluid, read and written).
#include <cstddef>
#include <memory>
#include <new>
#include <vector>

#include "lbm/grid/Block.h"

namespace ballast::lbm {

template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  bool operator==(const AlignedAllocator&) const { return true; }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

// Populations of one lattice of Q directions over one block. T is the storage precision.
template <class L, class T = double>
class PdfField {
 public:
  explicit PdfField(const Block& b) : cells_(b.cellCount()), data_(std::size_t(L::Q) * cells_, T(0)) {}
  T& operator()(int q, std::size_t cell) { return data_[std::size_t(q) * cells_ + cell]; }
  T operator()(int q, std::size_t cell) const { return data_[std::size_t(q) * cells_ + cell]; }
  T* direction(int q) { return data_.data() + std::size_t(q) * cells_; }
  const T* direction(int q) const { return data_.data() + std::size_t(q) * cells_; }
  std::size_t cells() const { return cells_; }
  AlignedVector<T>& raw() { return data_; }
  const AlignedVector<T>& raw() const { return data_; }

 private:
  std::size_t cells_;
  AlignedVector<T> data_;
};

}  // namespace ballast::lbm
