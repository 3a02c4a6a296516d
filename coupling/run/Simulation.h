#pragma once
// Runs a scene: the time loop with its inlet law, health checks, time series, VTK output,
// checkpoints, progress line and the final summary.json. Exit codes: 0 done, 3 unstable,
// 4 output error (bad input is refused before a Simulation exists).
#include <array>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "coupling/analysis/PickUp.h"
#include "coupling/output/Checkpoint.h"
#include "coupling/output/SeriesTable.h"
#include "coupling/run/StoneGroup.h"
#include "coupling/resolved/ResolvedCoupling.h"
#include "coupling/unresolved/UnresolvedCoupling.h"
#include "coupling/output/VtkSeries.h"
#include "coupling/scene/Derived.h"
#include "coupling/scene/Scene.h"
#include "lbm/Fluid.h"

namespace ballast::coupling {

struct RunOptions {
  std::filesystem::path out = "out";
  bool quiet = false;
  bool restart = false;  // continue from out/checkpoint.h5
};

// A run over several blocks (MPI ranks, app/main.cpp under mpirun): given the geometry's periodic
// axes, the exchange with the other blocks (lbm/grid/PlaneExchange.h). Empty: one block. Every
// block runs its part of the fluid; block 0 writes the series, the summary and the .pvd, each
// block its .vti piece and its checkpoint file. Scenes with [stones] run on one block only.
using Decompose = std::function<lbm::HaloPtr(std::array<bool, 3> periodic)>;

struct RunResult {
  int exitCode = 0;
  std::string status;   // "completed", "unstable"
  std::string message;
};

// The scene stored in dir/checkpoint.h5, with further overrides (for `ballast run --restart`).
Scene restartScene(const std::filesystem::path& dir, const std::vector<std::string>& overrides = {});

class Simulation {
 public:
  Simulation(Scene scene, RunOptions options, const Decompose& decompose = {});
  RunResult run();

  const lbm::Fluid& fluid() const { return *fluid_; }
  const StoneGroup* stones() const { return stones_.get(); }
  // Lines for the terminal: the pick-up velocities found so far (scenes with stones).
  std::string pickUpReport() const;
  const Derived& derived() const { return derived_; }
  const SeriesTable& series() const { return series_; }

 private:
  double time() const { return double(fluid_->steps()) * derived_.units.dt; }
  void applyInlet();
  std::array<double, 2> faceFluxes() const;  // kg/s across the first and the last interior face
  void sample();
  void writeVtk();
  void writeCheckpoint();
  void restartFromCheckpoint(const CheckpointData& d);
  void buildStones(const CheckpointData* restart);
  void progress(bool final);
  void writeSummary(const RunResult& r);
  nlohmann::json pickUpJson() const;
  StoneSeries stoneSeries() const;
  std::optional<std::string> pickUpStop() const;
  std::optional<std::string> stoneInstability(double uMax_m_s) const;
  std::optional<std::string> checkHealth();
  std::string healthMessage(const std::optional<lbm::Instability>& bad, const std::optional<std::string>& stone) const;
  static std::int64_t interval(double every_s, double dt);
  int blocks() const { return halo_ ? halo_->blockCount() : 1; }
  bool root() const { return !halo_ || halo_->rank() == 0; }  // the block that writes shared files
  double sumOverBlocks(double x) const { return halo_ ? halo_->sumOverBlocks(x) : x; }
  double maxOverBlocks(double x) const { return halo_ ? halo_->maxOverBlocks(x) : x; }
  std::filesystem::path checkpointPath() const;  // this block's checkpoint file

  Scene scene_;
  Derived derived_;
  RunOptions options_;
  std::unique_ptr<lbm::Geometry> geometry_;
  lbm::HaloPtr halo_;                               // null: one block
  std::unique_ptr<lbm::Fluid> fluid_;
  std::unique_ptr<StoneGroup> stones_;              // [stones] only
  std::unique_ptr<UnresolvedCoupling> coupling_;    // [stones], coupling.route = "unresolved"
  std::unique_ptr<ResolvedCoupling> resolved_;      // [stones], coupling.route = "resolved"
  SeriesTable series_;
  VtkSeries pvd_;
  std::size_t fluidCells_ = 0;
  double stepSeconds_ = 0.0;
  std::int64_t stepsThisRun_ = 0;
  std::array<double, 2> fluxBeforeSample_{0.0, 0.0};  // faceFluxes() one step before the sample
  std::int64_t seriesInterval_ = 1, vtkInterval_ = 0, checkpointInterval_ = 0;  // steps; 0 = never
  std::chrono::steady_clock::time_point start_, lastProgress_, lastFlush_;
  std::int64_t lastCheckpointStep_ = -1;
};

}  // namespace ballast::coupling
