#pragma once
// Drag calibration: one fixed sphere in a uniform stream (the `ballast drag` command).
// Domain: W x W x L cells, periodic in x and y (a square array of spheres of pitch W, i.e. a
// blockage (D/W)^2 per cell of the array), velocity inlet at z = 0 with the uniform stream U,
// pressure outlet at z = L; the sphere centre sits at (W/2 + offset, W/2, L/3). The drag is the momentum
// exchange force averaged once it has settled (steady) or become stationary (a shedding wake):
// coupling/resolved/drag/DragConvergence.h.
//   Cd = 2 F_z / (rho U^2 pi D^2 / 4),  Re = rho U D / mu (Newtonian), Re_PL = rho U^(2-n) D^n / K.
#include <functional>
#include <string>
#include <vector>

#include "coupling/resolved/drag/DragConvergence.h"
#include "coupling/resolved/momentum_exchange/MomentumExchange.h"
#include "lbm/Fluid.h"

namespace ballast::coupling {

struct DragCase {
  double re = 10.0;
  double n = 1.0;                 // power-law index (1: Newtonian)
  double cellsPerDiameter = 16.0;
  double widthDiameters = 8.0;    // W / D
  double lengthDiameters = 12.0;  // L / D
  double offsetCells = 0.0;       // the sphere's centre off the box axis along x, in cells: seeds
                                  // the asymmetry an exactly symmetric box leaves to round-off
  double maxVelocity = 0.08;      // lattice inlet speed cap (Mach 0.14)
  double targetNu = 0.1;          // preferred lattice viscosity (sets U at low Re)
  bool les = false;               // an LES closure (needed at Re ~ 1000)
  lbm::LesModel lesModel = lbm::LesModel::Smagorinsky;  // its model (Cs 0.17, or WALE Cw 0.325)
  bool absorbingOutlet = false;   // the outlet lets plane pressure waves out (lbm/boundary/PressureOutlet.h)
  lbm::CollisionKind collision = lbm::CollisionKind::TRT;
  double trtMagic = 3.0 / 16.0;   // TRT's Lambda = (tau+ - 1/2)(tau- - 1/2)
  lbm::Precision precision = lbm::Precision::Double;  // storage of the populations
  SphereBoundary boundary = SphereBoundary::Bouzidi;
  double flowThroughs = 3.0;      // minimum run length in L / U
  double tolerance = 2e-3;        // relative change of the window-mean drag that counts as steady,
                                  // and the largest relative standard error of a stationary mean
  double batchDiameters = 10.0;   // batch of the stationary rule in D / U (a shedding period is 5-8)
  int halfBatches = 4;            // the stationary rule compares two halves of this many batches
  long maxSteps = 200000;
};

struct DragResult {
  double cd = 0.0, referenceCd = 0.0, error = 0.0;  // error = cd / referenceCd - 1
  double blockage = 0.0;                            // (D / W)^2
  double latticeU = 0.0, latticeNu = 0.0;           // Newtonian nu, or K for power law
  long steps = 0;
  DragRule rule = DragRule::None;
  double uncertainty = 0.0;  // relative: DragConvergence::uncertainty()
  std::string instability;   // where, when and which quantity, if the fluid went unstable (Cd NaN)
  double wallSeconds = 0.0;
  bool converged() const { return rule != DragRule::None; }
};

// The lattice of a case: the inlet speed U (lattice units) and the fluid (nu, or K with floor and
// cap), as runFixedSphereDrag uses them.
struct DragLattice {
  double U = 0.0;
  lbm::FluidModel model;
};
DragLattice dragLattice(const DragCase& c);

// What a run writes besides its result: every `vtkEvery` steps (0: never) the flow as a .vti frame
// of a .pvd series in `folder`, in units of the sphere's diameter D (lengths), the stream U
// (velocity) and rho U^2 (pressure), so a run is looked at in ParaView like any scene.
struct DragOutput {
  std::string folder;
  long vtkEvery = 0;
};

// onBatch, if given, is called with the step and the Cd of each batch as it closes (progress).
// Every D / U steps, and whenever the force is not finite, the fluid is checked (density in
// [0.5, 2], |u| <= 0.5); an unstable run stops there with DragResult::instability set.
DragResult runFixedSphereDrag(const DragCase& c, const std::function<void(long step, double cd)>& onBatch = {},
                              const DragOutput& output = {});

// Writes "Re,n,cells_per_diameter,Cd,reference_Cd,error,blockage,steps,converged,rule,cd_uncertainty,
// wall_s" (atomic rename); rule is steady, stationary, none or unstable.
void writeDragTable(const std::string& path, const std::vector<DragCase>& cases, const std::vector<DragResult>& results);

}  // namespace ballast::coupling
