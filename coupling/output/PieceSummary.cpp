#include "coupling/output/PieceSummary.h"

#include <array>
#include <sstream>

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include "coupling/output/AtomicFile.h"

namespace ballast::coupling {

namespace {
// The points a block's piece covers: its cells, plus the first plane of the block above it.
std::string extent(const lbm::Block& b, std::array<int, 3> whole) {
  std::ostringstream s;
  for (int a = 0; a < 3; ++a) {
    const int end = b.origin[a] + b.size[a];
    s << (a ? " " : "") << b.origin[a] << " " << (end < whole[a] ? end : end - 1);
  }
  return s.str();
}
}  // namespace

// VTK XML format, "Parallel File Formats" (VTK User's Guide, 11th ed., Sec. 19.3: PImageData).
void writePieceSummary(const std::filesystem::path& pvti, vtkImageData& sample, const std::vector<ImagePiece>& pieces,
                       std::array<int, 3> wholeCells) {
  const lbm::Block whole(wholeCells);
  double origin[3], spacing[3];
  sample.GetOrigin(origin);
  sample.GetSpacing(spacing);
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <PImageData WholeExtent=\"" << extent(whole, wholeCells) << "\" GhostLevel=\"0\" Origin=\"" << origin[0] << " "
    << origin[1] << " " << origin[2] << "\" Spacing=\"" << spacing[0] << " " << spacing[1] << " " << spacing[2]
    << "\">\n    <PPointData>\n";
  vtkPointData* pd = sample.GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k) {
    vtkDataArray* a = pd->GetArray(k);
    if (!a) continue;
    const bool uchar = a->GetDataType() == VTK_UNSIGNED_CHAR;
    x << "      <PDataArray type=\"" << (uchar ? "UInt8" : "Float64") << "\" Name=\"" << a->GetName()
      << "\" NumberOfComponents=\"" << a->GetNumberOfComponents() << "\"/>\n";
  }
  x << "    </PPointData>\n";
  for (const ImagePiece& p : pieces) x << "    <Piece Extent=\"" << extent(p.block, wholeCells) << "\" Source=\"" << p.file << "\"/>\n";
  x << "  </PImageData>\n</VTKFile>\n";
  writeTextAtomically(pvti, x.str());
}

}  // namespace ballast::coupling
