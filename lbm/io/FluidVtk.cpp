#include "lbm/io/FluidVtk.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include "lbm/grid/Halo.h"

namespace ballast::lbm {

namespace {

// One output array as per-cell component fields of the block (ghosts included, so that a halo
// can fill the layer a piece shares with its high neighbour).
struct OutputArray {
  const char* name;
  int components;
  std::vector<std::vector<double>> values;
};

}  // namespace

vtkSmartPointer<vtkImageData> fluidToVtk(const Fluid& fluid, const UnitConverter& units, PlaneExchange* halo,
                                         std::array<int, 3> wholeCells) {
  const Block& b = fluid.block();
  const std::size_t cells = b.cellCount();
  const double* eps = fluid.volumeFraction();  // volume-averaged fluid only
  const KEpsilonTransport* rans = fluid.rans();  // k-epsilon fields, SI: k m^2/s^2, eps m^2/s^3, nu_t m^2/s
  std::vector<OutputArray> arrays = {{"velocity", 3, {}}, {"pressure", 1, {}}, {"apparent_viscosity", 1, {}},
                                     {"shear_rate", 1, {}}};
  if (eps) arrays.push_back({"void_fraction", 1, {}});
  if (rans) {
    arrays.push_back({"turbulent_kinetic_energy", 1, {}});
    arrays.push_back({"dissipation_rate", 1, {}});
    arrays.push_back({"eddy_viscosity", 1, {}});
  }
  arrays.push_back({"cell_type", 1, {}});
  for (OutputArray& a : arrays) a.values.assign(std::size_t(a.components), std::vector<double>(cells, 0.0));
  auto& velocity = arrays[0].values;
  auto& pressure = arrays[1].values[0];
  auto& viscosity = arrays[2].values[0];
  auto& shear = arrays[3].values[0];
  auto& type = arrays.back().values[0];
  const std::size_t extra = eps ? 5 : 4;
  const double c = units.dx / units.dt;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        const CellType t = fluid.flags()[i];
        type[i] = double(static_cast<unsigned char>(t));
        if (eps) arrays[4].values[0][i] = eps[i];
        if (rans) {
          arrays[extra].values[0][i] = rans->k()[i] * c * c;
          arrays[extra + 1].values[0][i] = rans->epsilon()[i] * c * c / units.dt;
          arrays[extra + 2].values[0][i] = units.viscosityToSI(rans->nuT()[i]);
        }
        if (t != CellType::Fluid) continue;  // non-fluid cells: zero velocity, pressure, viscosity
        const CellState s = fluid.cell(i);
        for (int a = 0; a < 3; ++a) velocity[std::size_t(a)][i] = units.velocityToSI(s.u[std::size_t(a)]);
        pressure[i] = units.pressureToSI(s.rho);
        viscosity[i] = units.viscosityToSI(s.nu) * units.rho;
        shear[i] = units.shearRateToSI(s.gammaDot);
      }

  // Structured pieces share their boundary points: a block with a neighbour above (inside the
  // whole grid) also writes that neighbour's first plane, which the halo brings.
  int hi[3];
  for (int a = 0; a < 3; ++a) hi[a] = b.size[a] - 1;
  if (halo) {
    std::vector<std::vector<double>*> fields;
    for (OutputArray& a : arrays)
      for (auto& v : a.values) fields.push_back(&v);
    HaloBuffers buffers;
    exchangeFields(b, *halo, fields, buffers);
    for (int a = 0; a < 3; ++a)
      if (halo->linked(a, 1) && b.origin[a] + b.size[a] < wholeCells[a]) ++hi[a];
  }

  auto image = vtkSmartPointer<vtkImageData>::New();
  // Extent in global cell indices, origin at the centre of global cell 0: the blocks of a
  // decomposition are pieces of one image (coupling/output/PieceSummary.h).
  image->SetExtent(b.origin[0], b.origin[0] + hi[0], b.origin[1], b.origin[1] + hi[1], b.origin[2], b.origin[2] + hi[2]);
  image->SetSpacing(units.dx, units.dx, units.dx);
  image->SetOrigin(0.5 * units.dx, 0.5 * units.dx, 0.5 * units.dx);
  const vtkIdType n = vtkIdType(hi[0] + 1) * (hi[1] + 1) * (hi[2] + 1);
  auto* pd = image->GetPointData();
  for (const OutputArray& a : arrays) {
    vtkSmartPointer<vtkDataArray> out;
    if (&a == &arrays.back()) out = vtkSmartPointer<vtkUnsignedCharArray>::New();
    else out = vtkSmartPointer<vtkDoubleArray>::New();
    out->SetName(a.name);
    out->SetNumberOfComponents(a.components);
    out->SetNumberOfTuples(n);
    vtkIdType k = 0;
    for (int z = 0; z <= hi[2]; ++z)
      for (int y = 0; y <= hi[1]; ++y)
        for (int x = 0; x <= hi[0]; ++x, ++k)
          for (int comp = 0; comp < a.components; ++comp)
            out->SetComponent(k, comp, a.values[std::size_t(comp)][b.index(x, y, z)]);
    pd->AddArray(out);
  }
  pd->SetActiveVectors("velocity");
  return image;
}

// From the moments' velocity and the shear rate the last collision settled on (Fluid::velocity,
// Fluid::shearRate), without colliding again; the slurry's own viscosity at that shear rate, so
// an eddy viscosity does not count. Planes in parallel; a maximum and counts do not depend on the
// order.
FluidStatistics fluidStatistics(const Fluid& fluid) {
  const FluidModel& m = fluid.model();
  const Block& b = fluid.block();
  const CellFlags& flags = fluid.flags();
  const PowerLawViscosity law = powerLawOf(m);
  std::size_t cells = 0, atFloor = 0, atCap = 0;
  double maxSpeed = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : cells, atFloor, atCap) reduction(max : maxSpeed)
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (flags[i] != CellType::Fluid) continue;
        ++cells;
        const std::array<double, 3> u = fluid.velocity(i);
        maxSpeed = std::max(maxSpeed, std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
        if (!m.powerLaw) continue;
        const double nu = law.nu(fluid.shearRate(i));
        atFloor += nu <= m.nuMin * (1.0 + 1e-9);
        atCap += nu >= m.nuMax * (1.0 - 1e-9);
      }
  return {cells, atFloor, atCap, maxSpeed};
}

}  // namespace ballast::lbm
