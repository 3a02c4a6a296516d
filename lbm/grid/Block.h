#pragma once
// A block is a box of interior cells surrounded by one ghost layer. Several blocks (one per MPI
// rank, later) tile the global domain; `origin` is the global coordinate of interior cell (0,0,0).
// Kernels only ever see one block, so a domain decomposition adds blocks, not kernel code.
// Each x-row is padded to a multiple of rowPad cells and the whole index space starts `lead`
// cells in, so that with 8-byte values interior cell x = 0 of every row starts a cache line and
// every y and z neighbour offset is a whole number of lines: the kernel's loads and stores then
// fall on whole lines (docs/performance.md, "Aligned rows"). The padding cells (the first `lead`
// cells and those after each row's +x ghost) are linked to by no cell and stay Wall.
#include <array>
#include <cstddef>
#include <cstdint>

namespace ballast::lbm {

struct Block {
  static constexpr int ghost = 1;  // enough for D3Q19/D3Q27 (|c| <= 1 per axis)
  static constexpr int rowPad = 8;  // cells: one 64-byte line of doubles
  static constexpr int lead = rowPad - ghost;  // padding cells before cell (-1, -1, -1)

  std::array<int, 3> size{};    // interior cells per axis
  std::array<int, 3> origin{};  // global index of interior cell (0,0,0)

  Block() = default;
  Block(std::array<int, 3> n, std::array<int, 3> o = {0, 0, 0}) : size(n), origin(o) {}

  // Allocated extent including ghosts (and, along x, the row padding); x runs fastest.
  int sx() const { return (size[0] + 2 * ghost + rowPad - 1) / rowPad * rowPad; }
  int sy() const { return size[1] + 2 * ghost; }
  int sz() const { return size[2] + 2 * ghost; }
  std::size_t cellCount() const { return lead + std::size_t(sx()) * sy() * sz(); }
  std::size_t interiorCount() const { return std::size_t(size[0]) * size[1] * size[2]; }

  // Local coordinates run from -1 (ghost) to size (ghost).
  std::size_t index(int x, int y, int z) const {
    return lead + (std::size_t(z + ghost) * sy() + (y + ghost)) * sx() + (x + ghost);
  }
  // The inverse of index(); a padding cell gets the coordinates of its place in the rows (x >
  // size[0]), the first `lead` ones x <= -2 in the row of cell (-1, -1, -1).
  std::array<int, 3> coords(std::size_t i) const {
    if (i < std::size_t(lead)) return {int(i) - lead - ghost, -ghost, -ghost};
    const std::size_t j = i - lead;
    return {int(j % sx()) - ghost, int((j / sx()) % sy()) - ghost, zOf(i)};
  }
  // coords(i)[2] with one division, for a cell that is not among the first `lead`.
  int zOf(std::size_t i) const { return int((i - lead) / (std::size_t(sx()) * sy())) - ghost; }
  // Signed index offset of the neighbour along integer velocity c.
  std::ptrdiff_t offset(const int c[3]) const {
    return c[0] + std::ptrdiff_t(c[1]) * sx() + std::ptrdiff_t(c[2]) * sx() * sy();
  }
  // The six face neighbours, in the order -x, +x, -y, +y, -z, +z, and their index offsets.
  static constexpr int axisSteps[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  std::array<std::ptrdiff_t, 6> axisOffsets() const {
    std::array<std::ptrdiff_t, 6> off{};
    for (int s = 0; s < 6; ++s) off[std::size_t(s)] = offset(axisSteps[s]);
    return off;
  }
  bool isRowPadding(std::size_t i) const {
    const int x = coords(i)[0];
    return x < -ghost || x > size[0];
  }
  bool isInterior(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < size[0] && y < size[1] && z < size[2];
  }
};

}  // namespace ballast::lbm
