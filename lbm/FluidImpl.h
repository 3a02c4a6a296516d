#pragma once
// The compile-time fluid behind the Fluid interface. Only makeFluid (lbm/Fluid.cpp) and the
// coupling's moving-boundary code, which needs typed access to populations, include this.
#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>

#include "lbm/Fluid.h"
#include "lbm/boundary/NoSlipWall.h"
#include "lbm/boundary/PressureOutlet.h"
#include "lbm/boundary/VelocityInlet.h"
#include "lbm/geometry/Voxelize.h"
#include "lbm/grid/Halo.h"
#include "lbm/grid/PdfField.h"
#include "lbm/kernel/StreamCollide.h"
#include "lbm/turbulence/WaleClosure.h"

namespace ballast::lbm {

template <class L, class T, class Collision, class Relaxation, class Forcing>
class FluidImpl final : public Fluid {
 public:
  using Kernel = StreamCollide<L, T, Collision, Relaxation, Forcing>;
  static constexpr bool volumeAveraged = std::is_same_v<Forcing, VolumeAveragedForce>;
  // k-epsilon or WALE: a per-cell nu_t field, updated after each step (eddy_).
  static constexpr bool withEddyField = Relaxation::TurbulenceModel::observesFlow;
  // Newtonian + Smagorinsky: the eddy viscosity follows the shear rate, which is not kept per cell.
  static constexpr bool viscosityNeedsInput = !Relaxation::needsState && Relaxation::TurbulenceModel::shearDependent;

  FluidImpl(const FluidModel& m, const Geometry& g, const Block& b, std::shared_ptr<PlaneExchange> halo, Kernel kernel)
      : model_(m), block_(b), halo_(halo ? std::move(halo) : std::make_shared<PeriodicSelf>(g.periodic())),
        flags_(voxelize(b, g, *halo_)), links_(findBoundaryLinks<L>(b, flags_, g, *halo_)),
        lattice_{PdfField<L, T>(b), PdfField<L, T>(b)},
        views_{{{View(lattice_[0], Layout::Collided, b), View(lattice_[0], Layout::Streamed, b)},
                {View(lattice_[1], Layout::Collided, b), View(lattice_[1], Layout::Streamed, b)}}},
        kernel_(kernel) {
    if constexpr (Relaxation::needsState) shear_.assign(b.cellCount(), 0.0);
    if constexpr (volumeAveraged) {
      for (int a = 0; a < 3; ++a) {
        source_[a].assign(b.cellCount(), 0.0);
        ub_[a].assign(b.cellCount(), 0.0);
        kernel_.forcing.source[a] = source_[a].data();
        kernel_.forcing.ub[a] = ub_[a].data();
      }
      beta_.assign(b.cellCount(), 0.0);
      kernel_.forcing.beta = beta_.data();
      eps_.assign(b.cellCount(), 1.0);
      mass_.assign(b.cellCount(), 0.0);
      kernel_.forcing.eps = eps_.data();
      kernel_.forcing.mass = mass_.data();
    }
    if constexpr (withEddyField) {
      if (m.rans.model != RansModel::None) {
        auto rans = std::make_unique<KEpsilonTransport>(b, links_, L::c, L::w, g, m.rans, m.wallScheme);
        if constexpr (Relaxation::needsState)
          rans->setViscosityLaw([v = kernel_.relaxation.viscosity](double sigma) { return v.nuAtStress(sigma); });
        if constexpr (volumeAveraged) rans->setVoidFraction(eps_.data());
        rans_ = rans.get();
        eddy_ = std::move(rans);
      } else {
        eddy_ = std::make_unique<WaleClosure>(b, m.wale, kWaleEddyViscosityCap);
      }
      auto& t = kernel_.relaxation.turbulence;
      t.nuT = eddy_->eddyViscosity();
      for (int a = 0; a < 3; ++a) t.velocity[a] = eddy_->velocity(a);
      t.shearRate = eddy_->shearRate();
      t.nuMolecular = eddy_->nuMolecular();
      eddy_->initialize(0.0);
    }
  }

  const FluidModel& model() const override { return model_; }
  const Block& block() const override { return block_; }
  const CellFlags& flags() const override { return flags_; }
  const HaloPtr& halo() const override { return halo_; }
  const BoundaryLinks& links() const override { return links_; }

  // Both lattices hold f^eq in the Collided layout: the current state, and (as the populations a
  // step pulled from) the input of the last step, so cell() reads the initial state.
  void initialize(const InitialState& init) override {
    current_ = 0, layout_ = Layout::Collided, kept_ = true, keptLayout_ = Layout::Collided;
    const View &now = current(), &before = kept();
    for (std::size_t i = 0; i < block_.cellCount(); ++i) {
      auto c = block_.coords(i);
      std::array<int, 3> g{c[0] + block_.origin[0], c[1] + block_.origin[1], c[2] + block_.origin[2]};
      double rho = 1.0;
      std::array<double, 3> u{0.0, 0.0, 0.0};
      init(g, rho, u);
      double feq[L::Q];
      equilibria<L>(rho, u.data(), 1.0, feq);
      for (int q = 0; q < L::Q; ++q) now.post(q, i) = before.post(q, i) = T(feq[q]);
    }
    if constexpr (Relaxation::needsState) std::fill(shear_.begin(), shear_.end(), 0.0);
    if constexpr (withEddyField) eddy_->initialize(meanSpeed());
    steps_ = 0;
  }

  void step() override {
    const View& in = current();
    exchangePopulations(block_, *halo_, in, haloBuffers_);
    applyNoSlipWall(block_, flags_, links_.wall, model_.wallScheme, in, wallLost_,
                    eddy_ ? eddy_->linkWallVelocity() : nullptr);
    applyVelocityInlet(links_.inlet, inlet_.data(), model_.rhoInlet, in);
    applyPressureOutlet(links_.outlet, outletDensity(in), in);
    if (hook_) hook_(*this);
    // In place the layout alternates; a step that keeps its input writes the other lattice.
    const int target = observeNext_ ? 1 - current_ : current_;
    const Layout after = observeNext_ ? Layout::Collided : otherLayout(layout_);
    kernel_(block_, flags_, in, view(target, after), shear_.data());
    kept_ = observeNext_, keptLayout_ = layout_;
    current_ = target, layout_ = after, observeNext_ = false;
    if constexpr (withEddyField) eddy_->update(flags_, *halo_);
    ++steps_;
  }
  std::int64_t steps() const override { return steps_; }
  void observeNextStep() override { observeNext_ = true; }

  void setInletVelocity(std::array<double, 3> u) override {
    inlet_ = u;
    if constexpr (withEddyField) eddy_->setInletVelocity(std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]));
  }
  const KEpsilonTransport* rans() const override { return rans_; }
  double* momentumSource(int axis) override {
    if constexpr (volumeAveraged) return source_[axis].data();
    return nullptr;
  }
  const double* momentumSource(int axis) const override {
    if constexpr (volumeAveraged) return source_[axis].data();
    return nullptr;
  }
  double* volumeFraction() override { return volumeAveraged ? eps_.data() : nullptr; }
  const double* volumeFraction() const override { return volumeAveraged ? eps_.data() : nullptr; }
  double* massSource() override { return volumeAveraged ? mass_.data() : nullptr; }
  double* dragCoefficient() override { return volumeAveraged ? beta_.data() : nullptr; }
  double* dragVelocity(int axis) override { return volumeAveraged ? ub_[axis].data() : nullptr; }

  // Re-collides the pre-collision populations of the last step (kept by the lattice it read)
  // without storing, so every derived quantity matches the kernel (with RANS up to the nu_t
  // update that followed the step).
  CellState cell(std::size_t i) const override {
    double f[L::Q], rho, uk[3], F[3];
    pulledMoments(i, f, rho, uk, F);
    const double ie = kernel_.forcing.invEps(i);
    CellState s;
    s.rho = rho;
    for (int a = 0; a < 3; ++a) s.u[a] = uk[a];
    double feq[L::Q];
    const double u[3] = {s.u[0], s.u[1], s.u[2]};
    equilibria<L>(rho, u, ie, feq);
    const Sym3 Pi = withForcingCorrection(nonEquilibriumStress<L>(f, feq), u, F, ie);
    const double P = shearMeasure(Pi, rho) * ie;
    const double guess = Relaxation::needsState ? shear_[i] : 0.0;
    Relaxed r = kernel_.relaxation.solve(P, guess, i);
    if (!Relaxation::shearDependent) r.gammaDot = P / r.tau;
    s.tau = r.tau;
    s.gammaDot = r.gammaDot;
    s.nu = (r.tau - 0.5) / 3.0;
    return s;
  }
  double shearRate(std::size_t i) const override {
    if constexpr (Relaxation::needsState) return shear_[i];
    else return cell(i).gammaDot;
  }
  double viscosity(std::size_t i) const override {
    if constexpr (Relaxation::needsState) return (kernel_.relaxation.tauAt(shear_[i], i) - 0.5) / 3.0;
    else if constexpr (!viscosityNeedsInput) return (kernel_.relaxation.tauAt(0.0, i) - 0.5) / 3.0;
    else return cell(i).nu;
  }
  bool viscosityNeedsObservation() const override { return viscosityNeedsInput; }
  std::array<double, 3> velocity(std::size_t i) const override {
    double f[L::Q], rho, F[3];
    std::array<double, 3> u;
    pulledMoments(i, f, rho, u.data(), F);
    return u;
  }

  // Mass the next streaming moves across the face between local planes z and z + 1 (both in this
  // block): the post-collision populations of this block's Fluid cells whose link crosses the face
  // into a Fluid (or neighbour-block Ghost) cell, upwards minus downwards. A link that ends at a wall
  // bounces back on the face and carries nothing across, so in a steady flow every face carries the
  // inflow exactly, over two steps: near tau = 1/2 one step's value oscillates with period two
  // (tests/lbm/test_inlet_flux.cpp). The cell-centre sum rho u_z, used before 2026-12-17, counted
  // the momentum a moving wall-function wall gives its cells and read 6 % high in the k-epsilon
  // water pipes.
  double massFluxZ(int z) const override {
    const View& now = current();
    double flux = 0.0;
    for (int q = 1; q < L::Q; ++q) {
      const int cz = L::c[q][2];
      if (cz == 0) continue;
      const int from = cz > 0 ? z : z + 1;  // the plane the population leaves
      const std::ptrdiff_t step = block_.offset(L::c[q]);
      for (int y = 0; y < block_.size[1]; ++y)
        for (int x = 0; x < block_.size[0]; ++x) {
          const std::size_t i = block_.index(x, y, from);
          const CellType to = flags_[std::size_t(std::ptrdiff_t(i) + step)];
          if (flags_[i] == CellType::Fluid && (to == CellType::Fluid || to == CellType::Ghost)) flux += cz * double(now.post(q, i));
        }
    }
    return flux;
  }

  double totalMass() const override {
    const View& now = current();
    double m = 0.0;
    for (int z = 0; z < block_.size[2]; ++z)
      for (int y = 0; y < block_.size[1]; ++y)
        for (int x = 0; x < block_.size[0]; ++x) {
          const std::size_t i = block_.index(x, y, z);
          if (flags_[i] != CellType::Fluid) continue;
          for (int q = 0; q < L::Q; ++q) m += now.post(q, i);
        }
    return m;
  }

  std::optional<Instability> findInstability(double rhoMin, double rhoMax, double uMax) const override {
    const View& now = current();
    for (int z = 0; z < block_.size[2]; ++z)
      for (int y = 0; y < block_.size[1]; ++y)
        for (int x = 0; x < block_.size[0]; ++x) {
          const std::size_t i = block_.index(x, y, z);
          if (flags_[i] != CellType::Fluid) continue;
          double rho = 0.0, j[3] = {0.0, 0.0, 0.0};
          for (int q = 0; q < L::Q; ++q) {
            const double v = now.post(q, i);
            rho += v;
            for (int a = 0; a < 3; ++a) j[a] += L::c[q][a] * v;
          }
          const std::array<int, 3> g{x + block_.origin[0], y + block_.origin[1], z + block_.origin[2]};
          if (!std::isfinite(rho) || rho < rhoMin || rho > rhoMax) return Instability{g, "density", rho};
          const double u = std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / rho;
          if (!std::isfinite(u) || u > uMax) return Instability{g, "velocity", u};
        }
    return std::nullopt;
  }

  LatticeInfo lattice() const override { return {L::Q, L::c, L::w, L::opp.data()}; }
  double population(int q, std::size_t i) const override { return double(current().post(q, i)); }
  double density(std::size_t i) const override {
    const View& now = current();
    double rho = 0.0;
    for (int q = 0; q < L::Q; ++q) rho += now.post(q, i);
    return rho;
  }
  void setPopulation(int q, std::size_t i, double v) override { current().post(q, i) = T(v); }
  void setCellType(std::size_t i, CellType t) override { flags_[i] = t; }
  void setBoundaryHook(std::function<void(Fluid&)> hook) override { hook_ = std::move(hook); }
  void bounceBackMovingLinks(const std::vector<WallLink>& links, WallScheme scheme,
                             const std::array<double, 3>* wallVelocity, std::array<double, 3>* momentum) override {
    applyMovingLinks(block_, flags_, links, scheme, current(), wallVelocity, momentum);
  }

  // Both lattices, the per-cell fields, then which lattice is current, its layout, whether the
  // other one holds the last step's input, and that input's layout.
  std::vector<double> saveState() const override {
    std::vector<double> s(lattice_[0].raw().begin(), lattice_[0].raw().end());
    s.insert(s.end(), lattice_[1].raw().begin(), lattice_[1].raw().end());
    for (const std::vector<double>* f : fields()) s.insert(s.end(), f->begin(), f->end());
    s.insert(s.end(), {double(current_), double(layout_), double(kept_), double(keptLayout_)});
    return s;
  }

  void loadState(const std::vector<double>& s, std::int64_t steps) override {
    const std::size_t n = lattice_[0].raw().size();
    std::size_t extra = 0;
    for (const std::vector<double>* f : fields()) extra += f->size();
    if (s.size() != 2 * n + extra + 4)
      throw std::runtime_error("checkpoint does not match this scene: " + std::to_string(s.size()) + " values, expected " +
                               std::to_string(2 * n + extra + 4) + " (2 lattices of " + std::to_string(L::Q) + " x " +
                               std::to_string(block_.cellCount()) + " cells in the layout of lbm/grid/Block.h, " +
                               std::to_string(extra) + " per-cell values, 4 flags): written for another grid, lattice "
                               "or physics, or by a build before the padded rows of 2026-12-24");
    for (int l = 0; l < 2; ++l)
      for (std::size_t k = 0; k < n; ++k) lattice_[l].raw()[k] = T(s[std::size_t(l) * n + k]);
    auto at = s.begin() + std::ptrdiff_t(2 * n);
    for (std::vector<double>* f : fields()) {
      std::copy(at, at + std::ptrdiff_t(f->size()), f->begin());
      at += std::ptrdiff_t(f->size());
    }
    current_ = int(at[0]), layout_ = Layout(int(at[1])), kept_ = at[2] != 0.0, keptLayout_ = Layout(int(at[3]));
    steps_ = steps;
  }

  // The kernel's traffic; an eddy-viscosity field adds nu_t read and the velocity written, and
  // for k-epsilon the shear rate and molecular viscosity written (ObservedEddyViscosity::observe).
  double bytesPerCellUpdate() const override {
    const double eddy = !eddy_ ? 0.0 : (eddy_->shearRate() ? 48.0 : 32.0);
    return 2.0 * L::Q * sizeof(T) + 1.0 + (Relaxation::needsState ? 24.0 : 0.0) + (volumeAveraged ? 72.0 : 0.0) + eddy;
  }

  // The per-cell state besides the populations, in checkpoint order (empty vectors when unused).
  std::vector<const std::vector<double>*> fields() const {
    std::vector<const std::vector<double>*> f;
    for (std::vector<double>* v : const_cast<FluidImpl*>(this)->fields()) f.push_back(v);
    return f;
  }
  std::vector<std::vector<double>*> fields() {
    std::vector<std::vector<double>*> f = {&shear_, &source_[0], &source_[1], &source_[2], &ub_[0],
                                           &ub_[1], &ub_[2], &beta_, &eps_, &mass_};
    if (eddy_)
      for (std::vector<double>* v : eddy_->state()) f.push_back(v);
    return f;
  }

  const Kernel& kernel() const { return kernel_; }

 private:
  using View = PopulationView<L, T>;
  // Lattice k in a layout (views of a const fluid are only read).
  const View& view(int k, Layout layout) const { return views_[std::size_t(k)][std::size_t(layout)]; }
  const View& current() const { return view(current_, layout_); }
  // The last step's input, still in the other lattice (a step observeNextStep() asked for).
  const View& kept() const {
    if (!kept_)
      throw std::logic_error("Fluid: the last step ran in place and did not keep the populations it collided; "
                             "call observeNextStep() before a step whose cells are asked for");
    return view(1 - current_, keptLayout_);
  }
  // The populations cell i pulled in the last step, their density, the velocity the forcing
  // gives them and its force.
  void pulledMoments(std::size_t i, double* f, double& rho, double* uk, double* F) const {
    const View& before = kept();
    for (int q = 0; q < L::Q; ++q) f[q] = before.incoming(q, i);
    double j[3];
    moments<L>(f, rho, j);
    kernel_.forcing.velocityAndForce(i, rho, j, uk, F);
  }
  FluidModel model_;
  Block block_;
  std::shared_ptr<PlaneExchange> halo_;  // fills the ghost layer: periodic self-copies or neighbour ranks
  HaloBuffers haloBuffers_;
  std::vector<double> wallLost_;  // scratch of applyNoSlipWall
  CellFlags flags_;
  BoundaryLinks links_;
  // The populations (memory layout: lbm/grid/PdfField.h): lattice_[current_] in layout_ holds
  // the current state; when kept_, the other lattice holds the last step's input in keptLayout_.
  PdfField<L, T> lattice_[2];
  std::array<std::array<View, 2>, 2> views_;  // [lattice][layout], built once
  int current_ = 0;
  Layout layout_ = Layout::Collided, keptLayout_ = Layout::Collided;
  bool kept_ = true, observeNext_ = false;
  std::vector<double> shear_;
  std::array<std::vector<double>, 3> source_, ub_;
  std::vector<double> eps_, mass_, beta_;
  Kernel kernel_;
  std::array<double, 3> inlet_{0.0, 0.0, 0.0};
  std::function<void(Fluid&)> hook_;
  std::int64_t steps_ = 0;
  std::unique_ptr<EddyViscosityField> eddy_;  // k-epsilon or WALE, when the closure needs one
  const KEpsilonTransport* rans_ = nullptr;  // eddy_ when it is the k-epsilon transport

  // The outlet's density this step: fixed, or absorbing the column's plane mode (the inlet's
  // mass per step is rho0 (u_in . e_z) A_in, lbm/geometry/Voxelize.cpp).
  double outletDensity(const View& in) const {
    if (!model_.absorbingOutlet) return model_.rhoOutlet;
    std::vector<double> law = outletOutflowLaw(links_.outlet, in);
    halo_->sumOverBlocks(law);
    const double fluxIn = model_.rhoInlet * inlet_[2] * links_.inletArea;
    return absorbingOutletDensity(model_.rhoOutlet, law, fluxIn, links_.outletArea);
  }

  // Mean speed of the fluid cells of all blocks (the k-epsilon initial intensity refers to it).
  double meanSpeed() const {
    const View& now = current();
    double sum = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < block_.cellCount(); ++i) {
      if (flags_[i] != CellType::Fluid) continue;
      double rho = 0.0, j[3] = {0.0, 0.0, 0.0};
      for (int q = 0; q < L::Q; ++q) {
        const double v = now.post(q, i);
        rho += v;
        for (int a = 0; a < 3; ++a) j[a] += L::c[q][a] * v;
      }
      sum += std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / rho;
      ++n;
    }
    const double cells = halo_->sumOverBlocks(double(n));
    return cells > 0.0 ? halo_->sumOverBlocks(sum) / cells : 0.0;
  }
};

}  // namespace ballast::lbm
