#include "coupling/scene/Scene.h"

#include <cmath>

#include "coupling/unresolved/forces/DragTable.h"
#include "coupling/unresolved/forces/LocalFluid.h"

namespace ballast::coupling {

Rheology stoneRheology(const FluidProperties& f) {
  return f.powerLaw ? Rheology{true, f.K_Pa_sn, f.n, f.floor_Pa_s, f.cap_Pa_s} : Rheology::newtonian(f.viscosity_Pa_s);
}

namespace {
lbm::FluidModel readLattice(CaseReader& r, Scene& s) {
  lbm::FluidModel m;
  m.lattice = r.choice("lattice.velocity_set", {"D3Q19", "D3Q27"}, "D3Q19") == "D3Q19" ? lbm::LatticeKind::D3Q19
                                                                                        : lbm::LatticeKind::D3Q27;
  const std::string op = r.choice("lattice.collision", {"bgk", "trt", "regularized"}, "trt");
  m.collision = op == "bgk" ? lbm::CollisionKind::BGK
                : op == "trt" ? lbm::CollisionKind::TRT : lbm::CollisionKind::Regularized;
  m.precision = r.choice("lattice.precision", {"double", "single"}, "double") == "double" ? lbm::Precision::Double
                                                                                          : lbm::Precision::Single;
  m.trtMagic = r.number("lattice.trt_magic", closed(1e-3, 1.0), 3.0 / 16.0);
  s.dx_m = r.number("lattice.dx_m", positive(1.0));
  if (r.has("lattice.dt_s")) {
    s.dt_s = r.number("lattice.dt_s", positive(10.0));
    // lattice.dt_s takes precedence (a restart that extends a ramp adds it to keep dt); a
    // target_mach beside it is read, so it is not an unknown key, and has no effect.
    if (r.has("lattice.target_mach")) r.number("lattice.target_mach", closed(1e-3, 0.5));
  } else {
    s.targetMach = r.number("lattice.target_mach", closed(1e-3, 0.5), 0.1);
  }
  s.maxMach = r.number("lattice.max_mach", closed(0.01, 0.6), 0.3);
  s.refuseBelowTauLimit = r.choice("lattice.stability_limit", {"refuse", "warn"}, "refuse") == "refuse";
  m.les = r.boolean("les.enabled", false);
  m.lesModel = r.choice("les.model", {"smagorinsky", "wale"}, "smagorinsky") == "wale" ? lbm::LesModel::Wale
                                                                                      : lbm::LesModel::Smagorinsky;
  if (m.lesModel == lbm::LesModel::Wale)
    m.wale = r.number("les.wale_constant", closed(0.0, 1.0), lbm::kWaleConstant);
  else
    m.smagorinsky = r.number("les.smagorinsky_constant", closed(0.0, 0.5), 0.17);
  const std::string rans = r.choice("rans.model", {"none", "k_epsilon", "lam_bremhorst"}, "none");
  s.rans.model = rans == "k_epsilon" ? lbm::RansModel::KEpsilon
                 : rans == "lam_bremhorst" ? lbm::RansModel::LamBremhorst : lbm::RansModel::None;
  if (s.rans.model != lbm::RansModel::None) {
    if (m.les)
      throw CaseError(r.source() + ": rans.model = \"" + rans +
                      "\" with les.enabled = true: choose one turbulence closure (allowed: les.enabled = false, or "
                      "rans.model = \"none\")");
    s.rans.inletIntensity = r.number("rans.inlet_intensity", closed(1e-4, 0.5), 0.05);
    s.rans.lengthScale_m = r.number("rans.inlet_length_scale_m", nonNegative(100.0), 0.0);
    s.rans.eddyViscosityCap_m2_s = r.number("rans.eddy_viscosity_cap_m2_s", nonNegative(1e3), 0.0);
  }
  return m;
}

FluidProperties readFluid(CaseReader& r) {
  FluidProperties f;
  f.density_kg_m3 = r.number("fluid.density_kg_m3", closed(1.0, 2e4));
  f.powerLaw = r.choice("fluid.rheology", {"newtonian", "power_law"}) == "power_law";
  if (f.powerLaw) {
    f.K_Pa_sn = r.number("fluid.consistency_K_Pa_sn", positive(1e4));
    f.n = r.number("fluid.flow_index_n", {0.05, 2.0});
    f.floor_Pa_s = r.number("fluid.viscosity_floor_Pa_s", positive(1e4));
    f.cap_Pa_s = r.number("fluid.viscosity_cap_Pa_s", positive(1e6));
    if (f.cap_Pa_s <= f.floor_Pa_s)
      throw CaseError(r.source() + ": fluid.viscosity_cap_Pa_s = " + std::to_string(f.cap_Pa_s) +
                      " must exceed fluid.viscosity_floor_Pa_s = " + std::to_string(f.floor_Pa_s));
  } else {
    f.viscosity_Pa_s = r.number("fluid.viscosity_Pa_s", positive(1e4));
  }
  return f;
}

Domain readDomain(CaseReader& r) {
  Domain d;
  d.pipe = r.choice("domain.shape", {"pipe", "box"}) == "pipe";
  if (d.pipe) {
    d.diameter_m = r.number("domain.pipe_diameter_m", positive(100.0));
    d.height_m = r.number("domain.height_m", positive(1e4));
    const bool periodicZ = r.boolean("domain.periodic_z", false);
    d.periodic = {false, false, periodicZ};
    d.flowZ = !periodicZ;
  } else {
    d.box_m = r.vector3("domain.box_size_m", positive(1e4));
    d.periodic = r.bool3("domain.periodic", std::array<bool, 3>{false, false, false});
    d.flowZ = r.boolean("domain.inlet_outlet_z", false);
    if (d.flowZ && d.periodic[2])
      throw CaseError(r.source() + ": domain.inlet_outlet_z = true needs domain.periodic[2] = false");
  }
  d.wall = r.choice("domain.wall", {"staircase", "bouzidi"}, "bouzidi") == "bouzidi" ? lbm::WallScheme::Bouzidi
                                                                                    : lbm::WallScheme::Staircase;
  d.bodyForce_N_m3 = r.vector3("domain.body_force_N_m3", closed(-1e7, 1e7), std::array<double, 3>{0, 0, 0});
  d.gravity_m_s2 = r.vector3("domain.fluid_gravity_m_s2", closed(-100.0, 100.0), std::array<double, 3>{0, 0, 0});
  return d;
}

lbm::InletLaw readInlet(CaseReader& r) {
  lbm::InletLaw law;
  const std::string kind = r.choice("inlet.law", {"constant", "ramp", "staircase", "table"}, "constant");
  if (kind == "constant") {
    law.kind = lbm::InletLaw::Kind::Constant;
    law.velocity = r.number("inlet.velocity_m_s", closed(-50.0, 50.0), 0.0);
  } else if (kind == "ramp") {
    law.kind = lbm::InletLaw::Kind::Ramp;
    law.rampStart = r.number("inlet.ramp_start_s", nonNegative(1e4), 0.5);
    law.rampRate = r.number("inlet.ramp_rate_m_s2", closed(0.0, 100.0), 0.2);
    if (r.has("inlet.ramp_max_m_s")) law.rampMax = r.number("inlet.ramp_max_m_s", closed(0.0, 50.0));
  } else if (kind == "staircase") {
    law.kind = lbm::InletLaw::Kind::Staircase;
    law.stepSize = r.number("inlet.step_m_s", closed(0.0, 10.0), 0.05);
    law.stepPeriod = r.number("inlet.step_period_s", positive(1e4), 3.0);
    law.stepOffset = r.number("inlet.step_offset_s", closed(-1e4, 1e4), 1.0);
  } else {
    const std::string path = r.path("inlet.table_csv");
    try {
      lbm::loadInletTable(path, law);
    } catch (const std::runtime_error& e) {
      throw CaseError(r.source() + ": " + e.what());
    }
  }
  return law;
}
StoneSettings readStones(CaseReader& r, const Domain& d) {
  StoneSettings s;
  s.enabled = r.hasSection("stones");
  if (!s.enabled) return s;
  if (!d.pipe || !d.flowZ)
    throw CaseError(r.source() + ": [stones] needs domain.shape = \"pipe\" with an inlet and outlet (domain.periodic_z = false)");
  s.diameter_m = r.number("stones.diameter_m", closed(1e-3, 0.5 * d.diameter_m));
  s.density_kg_m3 = r.number("stones.density_kg_m3", closed(1000.0, 2e4), 2650.0);
  s.shapeFactor = r.number("stones.shape_factor", closed(0.5, 1.0), 1.0);
  const bool byCount = r.has("stones.count"), byMass = r.has("stones.total_mass_kg");
  if (byCount == byMass)
    throw CaseError(r.source() + ": [stones] needs exactly one of stones.count and stones.total_mass_kg");
  if (byCount) s.count = long(r.integer("stones.count", 1, 100000));
  else s.totalMass_kg = r.number("stones.total_mass_kg", positive(1e4));
  s.screenHeight_m = r.number("stones.screen_height_m", closed(0.0, 0.5 * d.height_m), 0.05);
  s.youngsModulus_Pa = r.number("stones.youngs_modulus_Pa", closed(1e5, 1e12), 5e7);
  s.poisson = r.number("stones.poisson_ratio", closed(0.0, 0.49), 0.25);
  s.settleMaxTime_s = r.number("stones.settle_max_time_s", closed(0.0, 100.0), 5.0);
  s.seed = r.integer("stones.seed", 0, 1LL << 62, 1);
  s.liftHeight_m = r.number("stones.lift_height_m", nonNegative(d.height_m), 0.0);
  auto pair = [&r](const std::string& prefix, dem::PairProperties p) {
    p.restitution = r.number("stones." + prefix + "restitution", positive(1.0), p.restitution);
    p.sliding_friction = r.number("stones." + prefix + "sliding_friction", closed(0.0, 10.0), p.sliding_friction);
    p.rolling_friction = r.number("stones." + prefix + "rolling_friction", closed(0.0, 1.0), p.rolling_friction);
    return p;
  };
  s.stoneStone = pair("", dem::table3BallastBallast());
  s.stoneWall = pair("wall_", dem::table3BallastWall());
  return s;
}

CouplingSettings readCoupling(CaseReader& r) {
  CouplingSettings c;
  c.resolved = r.choice("coupling.route", {"unresolved", "resolved"}, "unresolved") == "resolved";
  c.demSlabs = r.choice("coupling.dem_decomposition", {"replicated", "slabs"}, "replicated") == "slabs";
  if (c.resolved) {
    c.bouzidi = r.choice("coupling.sphere_boundary", {"bouzidi", "simple"}, "bouzidi") == "bouzidi";
    c.lubrication = r.boolean("coupling.lubrication", true);
    c.averageTwoSteps = r.boolean("coupling.average_two_steps", false);
    c.demSubsteps = int(r.integer("coupling.dem_substeps", 0, 100000, 0));
    return c;
  }
  c.drag = r.choice("coupling.drag", {"schiller_naumann", "ganser", "gidaspow", "table"}, "schiller_naumann");
  if (c.drag == "table") c.dragTablePath = r.path("coupling.drag_table_csv");
  // The dense-bed law is written for the mean interstitial velocity the sampling gives, so the
  // correction (forces/SelfInducedVelocity.h) is for the single-stone laws only.
  c.selfInducedCorrection = r.boolean("coupling.self_induced_correction", true) && c.drag != "gidaspow";
  c.buoyancy = r.boolean("coupling.buoyancy", true);
  c.convection = r.boolean("coupling.pressure_gradient_convection", true);
  c.saffman = r.boolean("coupling.saffman", true);
  c.magnus = r.boolean("coupling.magnus", true);
  c.turbulentDispersion = r.boolean("coupling.turbulent_dispersion", false);
  c.particleShearRate = r.choice("coupling.drag_viscosity", {"stone_shear", "cell"}, "stone_shear") == "stone_shear";
  c.kernelRadiusFactor = r.number("coupling.kernel_radius_factor", closed(1.0, 4.0), 3.0);
  c.voidFractionMin = r.number("coupling.void_fraction_min", closed(1e-3, 0.9), 0.05);
  c.demSubsteps = int(r.integer("coupling.dem_substeps", 0, 100000, 0));
  if (c.selfInducedCorrection && (c.drag == "schiller_naumann" || c.drag == "ganser") && c.kernelRadiusFactor < 1.5)
    throw CaseError(r.source() + ": coupling.kernel_radius_factor = " + std::to_string(c.kernelRadiusFactor) +
                    " is below 1.5, where coupling.self_induced_correction = true has no solution (K beta >= 1): "
                    "use >= 1.5 (3 is accurate to 1 %) or switch the correction off");
  return c;
}
}  // namespace

Scene readScene(CaseReader& r) {
  Scene s;
  s.name = r.text("run.name", "scene");
  s.endTime_s = r.number("run.end_time_s", positive(1e6));
  s.model = readLattice(r, s);
  s.fluid = readFluid(r);
  s.domain = readDomain(r);
  if (s.domain.flowZ) {
    s.inlet = readInlet(r);
    s.profile = r.choice("inlet.profile", {"plug", "developed"}, "plug") == "plug" ? lbm::InletProfile::Plug
                                                                                  : lbm::InletProfile::Developed;
    s.outletPressure_Pa = r.number("outlet.pressure_Pa", closed(-1e7, 1e7), 0.0);
    s.model.absorbingOutlet = r.boolean("outlet.absorbing", false);
  }
  s.stones = readStones(r, s.domain);
  if (s.stones.enabled) {
    s.coupling = readCoupling(r);
    if (s.stones.shapeFactor != 1.0 && (s.coupling.resolved || (s.coupling.drag != "ganser" && s.coupling.drag != "gidaspow")))
      throw CaseError(r.source() + ": stones.shape_factor = " + std::to_string(s.stones.shapeFactor) +
                      " acts only through coupling.drag = \"ganser\" or \"gidaspow\" (unresolved route; resolved stones "
                      "are spheres): set one of those drag laws or leave the shape factor at 1");
    if (s.coupling.turbulentDispersion && (s.coupling.resolved || s.rans.model == lbm::RansModel::None))
      throw CaseError(r.source() + ": coupling.turbulent_dispersion = true needs the unresolved route with rans.model = "
                      "\"k_epsilon\" or \"lam_bremhorst\" (its k and epsilon set the fluctuation): set one or switch it off");
    if (s.coupling.drag == "table") {  // readable, and holding rows for this fluid: checked now
      try {
        DragTable::load(s.coupling.dragTablePath, s.fluid.powerLaw ? s.fluid.n : 1.0);
      } catch (const CaseError& e) {
        throw CaseError(r.source() + ": coupling.drag_table_csv: " + e.what());
      }
    }
    s.pumpMargin = r.number("analysis.pump_margin", closed(0.0, 2.0), 0.2);
    s.stopAtPickUp = r.boolean("analysis.stop_at_pickup", false);
    s.stopDelay_s = r.number("analysis.stop_delay_s", closed(0.0, 100.0), 0.2);
  }
  s.output.vtkEvery_s = r.number("output.vtk_every_s", nonNegative(1e6), 0.0);
  s.output.seriesEvery_s = r.number("output.series_every_s", nonNegative(1e6), 0.0);
  s.output.checkpointEvery_s = r.number("checkpoint.every_s", nonNegative(1e6), 0.0);
  s.output.healthEvery = r.integer("run.health_check_every_steps", 1, 1000000, 50);
  r.finish();
  s.resolvedToml = r.resolved();
  return s;
}

}  // namespace ballast::coupling
