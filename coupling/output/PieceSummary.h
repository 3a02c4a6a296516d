#pragma once
// The summary file (.pvti) of a fluid written as one .vti piece per block of a decomposition:
// ParaView opens it as one image. Each piece is lbm::fluidToVtk of its block (extent in global
// cell indices, common origin, written with the halo so that it shares its high boundary plane
// with the next block); the summary lists the whole extent, the arrays (names, types and
// components, from one piece) and every piece's extent and file.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <vtkImageData.h>

#include "lbm/grid/Block.h"

namespace ballast::coupling {

struct ImagePiece {
  lbm::Block block;
  std::string file;  // relative to the summary's folder
};

// Written atomically (coupling/output/AtomicFile.h).
// wholeCells: the global grid (a piece's extent reaches one plane further where a block follows).
void writePieceSummary(const std::filesystem::path& pvti, vtkImageData& sample, const std::vector<ImagePiece>& pieces,
                       std::array<int, 3> wholeCells);

}  // namespace ballast::coupling
