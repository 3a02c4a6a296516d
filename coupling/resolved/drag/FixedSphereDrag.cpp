#include "coupling/resolved/drag/FixedSphereDrag.h"

#include <vtkNew.h>
#include <vtkXMLImageDataWriter.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "coupling/output/AtomicFile.h"
#include "coupling/output/VtkSeries.h"
#include "coupling/resolved/drag/DragReference.h"
#include "lbm/Health.h"
#include "lbm/geometry/Box.h"
#include "lbm/io/FluidVtk.h"

namespace ballast::coupling {

namespace {
// Empty while the fluid is healthy (lbm/Health.h, as for every run), else what went wrong.
std::string instability(const lbm::Fluid& fluid, double force, long step) {
  std::ostringstream s;
  if (const auto bad = lbm::findInstability(fluid))
    s << "unstable at step " << step << ": " << lbm::describe(*bad);
  else if (!std::isfinite(force))
    s << "unstable at step " << step << ": the drag force is " << force;
  return s.str();
}
// The flow after an observed step as a .vti frame of the case's series.
void writeFlowFrame(const lbm::Fluid& fluid, const lbm::UnitConverter& units, const std::filesystem::path& folder,
                    long step, VtkSeries& series) {
  char name[48];
  std::snprintf(name, sizeof name, "vtk/fluid_%08ld.vti", step);
  vtkNew<vtkXMLImageDataWriter> writer;
  writeVtkAtomically(folder / name, *writer, lbm::fluidToVtk(fluid, units));
  series.add(double(step) * units.dt, 0, name);
}
}  // namespace

DragLattice dragLattice(const DragCase& c) {
  const double D = c.cellsPerDiameter;
  DragLattice l;
  // Lattice speed: the preferred viscosity at low Re, capped by the Mach limit at high Re.
  l.U = std::min(c.maxVelocity, c.re * c.targetNu / D);
  lbm::FluidModel& m = l.model;
  if (c.n == 1.0) {
    m.nu = l.U * D / c.re;  // Re = U D / nu
  } else {
    m.powerLaw = true;
    m.powerLawN = c.n;
    m.powerLawK = std::pow(l.U, 2.0 - c.n) * std::pow(D, c.n) / c.re;  // Re_PL = U^(2-n) D^n / K
    // Floor and cap far outside the shear rates near the sphere (~U/D .. 10 U/D), so the fluid
    // is a pure power law where the drag is made; the cap only acts in the far, unsheared stream.
    m.nuMin = 0.002;
    m.nuMax = 1.0;
    m.nu = std::clamp(m.powerLawK * std::pow(l.U / D, c.n - 1.0), m.nuMin, m.nuMax);
  }
  m.les = c.les, m.lesModel = c.lesModel;
  m.absorbingOutlet = c.absorbingOutlet;
  m.collision = c.collision;
  m.trtMagic = c.trtMagic;
  m.precision = c.precision;
  return l;
}

DragResult runFixedSphereDrag(const DragCase& c, const std::function<void(long, double)>& onBatch,
                              const DragOutput& output) {
  const auto t0 = std::chrono::steady_clock::now();
  const double D = c.cellsPerDiameter;
  const int W = int(std::lround(c.widthDiameters * D)), Lz = int(std::lround(c.lengthDiameters * D));
  const DragLattice lattice = dragLattice(c);
  const double U = lattice.U;
  const lbm::FluidModel& m = lattice.model;
  lbm::Box box({W, W, Lz}, {true, true, false}, true);
  auto fluid = lbm::makeFluid(m, box, lbm::Block({W, W, Lz}));
  fluid->setInletVelocity({0.0, 0.0, U});
  fluid->initialize([U](std::array<int, 3>, double& rho, std::array<double, 3>& u) { rho = 1.0; u = {0, 0, U}; });
  const std::vector<LatticeSphere> spheres{
      {Eigen::Vector3d(W / 2.0 + c.offsetCells, W / 2.0, Lz / 3.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), D / 2.0}};
  SphereMapping mapping(*fluid);
  mapping.map(*fluid, spheres);
  double fz = 0.0;
  MomentumExchange exchange;
  fluid->setBoundaryHook([&](lbm::Fluid& f) { fz = exchange.apply(f, spheres, mapping, c.boundary)[0].force[2]; });

  // Window = one flow-through of the sphere (D / U) or a viscous time D^2/nu, whichever is longer;
  // the stationary rule's batches are batchDiameters D / U, at most a window.
  const long window = std::max(50L, long(std::max(D / U, 0.25 * D * D / m.nu)));
  const long batch = std::max(50L, long(c.batchDiameters * D / U));
  const long minSteps = long(c.flowThroughs * Lz / U);
  const long healthEvery = std::max(1L, long(D / U));  // one pass over the fluid per D / U: ~1 %
  DragConvergence convergence(window, batch, c.halfBatches, c.tolerance);
  const double cdPerForce = 2.0 / (U * U * M_PI * D * D / 4.0);  // Cd = 2 F / (rho U^2 A), rho = 1
  DragResult r;
  long step = 0;
  // Lengths in D, velocities in U: dx = 1 / D, dt = U / D (lattice U).
  const lbm::UnitConverter flowUnits{1.0 / D, U / D, 1.0};
  VtkSeries series(std::filesystem::path(output.folder) / "series.pvd");
  auto framed = [&](long s) { return output.vtkEvery > 0 && s % output.vtkEvery == 0; };
  if (output.vtkEvery > 0) prepareOutputDirectory(std::filesystem::path(output.folder) / "vtk");
  while (step < c.maxSteps) {
    if (framed(step + 1)) fluid->observeNextStep();  // the frame reads the cells
    fluid->step();
    ++step;
    if (framed(step)) writeFlowFrame(*fluid, flowUnits, output.folder, step, series);
    const bool done = convergence.add(fz, step >= minSteps);
    if (step % healthEvery == 0 || !std::isfinite(fz)) {
      r.instability = instability(*fluid, fz, step);
      if (!r.instability.empty()) break;
    }
    if (onBatch && !std::isnan(convergence.closedBatch())) onBatch(step, cdPerForce * convergence.closedBatch());
    if (done) break;
  }
  r.rule = convergence.rule();
  r.uncertainty = convergence.uncertainty();
  r.steps = step;
  r.cd = r.instability.empty() ? cdPerForce * convergence.mean() : std::numeric_limits<double>::quiet_NaN();
  r.referenceCd = referenceCd(c.re, c.n);
  r.error = r.cd / r.referenceCd - 1.0;
  r.blockage = 1.0 / (c.widthDiameters * c.widthDiameters);
  r.latticeU = U;
  r.latticeNu = c.n == 1.0 ? m.nu : m.powerLawK;
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void writeDragTable(const std::string& path, const std::vector<DragCase>& cases, const std::vector<DragResult>& results) {
  std::ostringstream s;
  s.precision(17);  // the unresolved route loads it as a drag law (DragTable): round-trip exact
  s << "Re,n,cells_per_diameter,Cd,reference_Cd,error,blockage,steps,converged,rule,cd_uncertainty,wall_s\n";
  for (std::size_t k = 0; k < cases.size() && k < results.size(); ++k) {
    const auto& c = cases[k];
    const auto& r = results[k];
    s << c.re << ',' << c.n << ',' << c.cellsPerDiameter << ',' << r.cd << ',' << r.referenceCd << ',' << r.error << ','
      << r.blockage << ',' << r.steps << ',' << (r.converged() ? 1 : 0) << ','
      << (r.instability.empty() ? dragRuleName(r.rule) : "unstable") << ','
      << r.uncertainty << ',' << r.wallSeconds << '\n';
  }
  writeTextAtomically(path, s.str());
}

}  // namespace ballast::coupling
