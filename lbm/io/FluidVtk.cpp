#include "lbm/io/FluidVtk.h"

#include <algorithm>
#include <cmath>

#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

namespace ballast::lbm {

namespace {
vtkSmartPointer<vtkDoubleArray> makeArray(const char* name, int components, vtkIdType n) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}
}  // namespace

vtkSmartPointer<vtkImageData> fluidToVtk(const Fluid& fluid, const UnitConverter& units) {
  const Block& b = fluid.block();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(b.size[0], b.size[1], b.size[2]);
  image->SetSpacing(units.dx, units.dx, units.dx);
  image->SetOrigin((b.origin[0] + 0.5) * units.dx, (b.origin[1] + 0.5) * units.dx, (b.origin[2] + 0.5) * units.dx);
  const vtkIdType n = vtkIdType(b.interiorCount());
  auto velocity = makeArray("velocity", 3, n);
  auto pressure = makeArray("pressure", 1, n);
  auto viscosity = makeArray("apparent_viscosity", 1, n);
  auto shear = makeArray("shear_rate", 1, n);
  const double* eps = fluid.volumeFraction();  // volume-averaged fluid only
  auto voidFraction = makeArray("void_fraction", 1, eps ? n : 0);
  const KEpsilonTransport* rans = fluid.rans();  // k-epsilon fields, SI: k m^2/s^2, eps m^2/s^3, nu_t m^2/s
  const vtkIdType nr = rans ? n : 0;
  auto tke = makeArray("turbulent_kinetic_energy", 1, nr);
  auto dissipation = makeArray("dissipation_rate", 1, nr);
  auto eddy = makeArray("eddy_viscosity", 1, nr);
  const double c = units.dx / units.dt;
  auto type = vtkSmartPointer<vtkUnsignedCharArray>::New();
  type->SetName("cell_type");
  type->SetNumberOfTuples(n);
  vtkIdType k = 0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x, ++k) {
        const std::size_t i = b.index(x, y, z);
        const CellType t = fluid.flags()[i];
        type->SetValue(k, static_cast<unsigned char>(t));
        if (eps) voidFraction->SetValue(k, eps[i]);
        if (rans) {
          tke->SetValue(k, rans->k()[i] * c * c);
          dissipation->SetValue(k, rans->epsilon()[i] * c * c / units.dt);
          eddy->SetValue(k, units.viscosityToSI(rans->nuT()[i]));
        }
        if (t != CellType::Fluid) {
          velocity->SetTuple3(k, 0.0, 0.0, 0.0);
          pressure->SetValue(k, 0.0);
          viscosity->SetValue(k, 0.0);
          shear->SetValue(k, 0.0);
          continue;
        }
        const CellState s = fluid.cell(i);
        velocity->SetTuple3(k, units.velocityToSI(s.u[0]), units.velocityToSI(s.u[1]), units.velocityToSI(s.u[2]));
        pressure->SetValue(k, units.pressureToSI(s.rho));
        viscosity->SetValue(k, units.viscosityToSI(s.nu) * units.rho);
        shear->SetValue(k, units.shearRateToSI(s.gammaDot));
      }
  auto* pd = image->GetPointData();
  pd->AddArray(velocity);
  pd->AddArray(pressure);
  pd->AddArray(viscosity);
  pd->AddArray(shear);
  if (eps) pd->AddArray(voidFraction);
  if (rans) pd->AddArray(tke), pd->AddArray(dissipation), pd->AddArray(eddy);
  pd->AddArray(type);
  pd->SetActiveVectors("velocity");
  return image;
}

FluidStatistics fluidStatistics(const Fluid& fluid) {
  FluidStatistics c;
  const FluidModel& m = fluid.model();
  const Block& b = fluid.block();
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const std::size_t i = b.index(x, y, z);
        if (fluid.flags()[i] != CellType::Fluid) continue;
        ++c.fluidCells;
        const CellState s = fluid.cell(i);
        c.maxSpeed = std::max(c.maxSpeed, std::sqrt(s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]));
        if (!m.powerLaw) continue;
        const double nuMolecular = m.les ? s.nu - m.smagorinsky * m.smagorinsky * s.gammaDot : s.nu;
        if (nuMolecular <= m.nuMin * (1.0 + 1e-9)) ++c.atFloor;
        if (nuMolecular >= m.nuMax * (1.0 - 1e-9)) ++c.atCap;
      }
  return c;
}

}  // namespace ballast::lbm
