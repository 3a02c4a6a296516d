// lbm_validation: long validation runs of the fluid core that do not fit in CI.
// Usage:
//   lbm_validation tgv1600 [--n 128] [--u 0.1] [--re 1600] [--cs 0.1] [--collision regularized|trt|bgk]
//                          [--lattice d3q19|d3q27] [--tend 20] [--sample 0.1] [--csv out.csv]
// Classical 3D Taylor-Green vortex (Brachet et al. 1983; 1st International Workshop on High-Order
// CFD Methods, case C3.3) in a periodic box of 2 pi L = n cells, lattice units:
//   u = U sin x cos y cos z, v = -U cos x sin y cos z, w = 0,
//   p = p0 + rho0 U^2/16 (cos 2x + cos 2y)(cos 2z + 2),   x = (g + 1/2) 2 pi / n,
// with Smagorinsky LES. Prints (and writes as CSV) t* = t U / L, E_k = <rho u.u/2> / U^2 and the
// dissipation rate eps* = -dE_k/dt* (central differences of the samples), then the peak of eps*.
// DNS reference (spectral, 512^3; van Rees et al. 2011, Workshop reference data): peak 0.0127 at t* ~ 9.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "lbm/Fluid.h"
#include "lbm/geometry/Box.h"

using namespace ballast::lbm;

namespace {

struct Args {
  int n = 128;
  double u = 0.1, re = 1600.0, cs = 0.1, tend = 20.0, sample = 0.1;
  std::string collision = "regularized", lattice = "d3q19", csv;
};

double kineticEnergy(const Fluid& f, const Block& b) {
  double e = 0.0;
  for (int z = 0; z < b.size[2]; ++z)
    for (int y = 0; y < b.size[1]; ++y)
      for (int x = 0; x < b.size[0]; ++x) {
        const CellState s = f.cell(b.index(x, y, z));
        e += 0.5 * s.rho * (s.u[0] * s.u[0] + s.u[1] * s.u[1] + s.u[2] * s.u[2]);
      }
  return e / double(b.interiorCount());
}

int tgv1600(const Args& a) {
  const int N = a.n;
  const double L = N / (2.0 * std::numbers::pi), U = a.u;
  FluidModel m;
  m.lattice = a.lattice == "d3q27" ? LatticeKind::D3Q27 : LatticeKind::D3Q19;
  m.collision = a.collision == "trt" ? CollisionKind::TRT
                : a.collision == "bgk" ? CollisionKind::BGK
                                       : CollisionKind::Regularized;
  m.nu = U * L / a.re;
  m.les = a.cs > 0.0;
  m.smagorinsky = a.cs;
  Box box({N, N, N}, {true, true, true});
  Block b({N, N, N});
  auto fluid = makeFluid(m, box, b);
  const double k = 2.0 * std::numbers::pi / N;
  fluid->initialize([&](std::array<int, 3> g, double& rho, std::array<double, 3>& u) {
    const double x = k * (g[0] + 0.5), y = k * (g[1] + 0.5), z = k * (g[2] + 0.5);
    u = {U * std::sin(x) * std::cos(y) * std::cos(z), -U * std::cos(x) * std::sin(y) * std::cos(z), 0.0};
    const double p = U * U / 16.0 * (std::cos(2 * x) + std::cos(2 * y)) * (std::cos(2 * z) + 2.0);
    rho = 1.0 + 3.0 * p;
  });
  const double tc = L / U;  // steps per convective time
  const long total = std::lround(a.tend * tc);
  const long every = std::max(1L, std::lround(a.sample * tc));
  std::printf("# TGV Re=%.0f N=%d U=%.4f nu=%.4e tau0=%.5f Cs=%.3f %s; %ld steps (%.1f per t*), sample every %ld\n",
              a.re, N, U, m.nu, 0.5 + 3 * m.nu, a.cs, m.describe().c_str(), total, tc, every);
  std::vector<double> t, e;
  const auto t0 = std::chrono::steady_clock::now();
  // Fluid::cell() is meaningful only after step() (it re-collides the last step's input), so the
  // first sample is taken after the first interval, not at t = 0.
  bool stable = true;
  for (long s = 1; s <= total; ++s) {
    fluid->step();
    if (s % every == 0 || s == total) {
      if (auto bad = fluid->findInstability(0.5, 1.5, 0.5)) {
        std::printf("# UNSTABLE at step %ld (t* = %.3f): %s = %g at (%d,%d,%d)\n", s, s / tc, bad->quantity.c_str(),
                    bad->value, bad->cell[0], bad->cell[1], bad->cell[2]);
        stable = false;
        break;
      }
      t.push_back(s / tc);
      e.push_back(kineticEnergy(*fluid, b) / (U * U));
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("# t*=%7.3f E_k=%.6f  (%.0f s, %.2f MLUPS)\n", t.back(), e.back(), wall,
                  double(s) * b.interiorCount() / wall / 1e6);
      std::fflush(stdout);
    }
  }
  FILE* out = a.csv.empty() ? nullptr : std::fopen(a.csv.c_str(), "w");
  if (out) std::fprintf(out, "t,Ek,eps\n");
  double peak = 0.0, tpeak = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    double eps = 0.0;
    if (i > 0 && i + 1 < t.size()) eps = -(e[i + 1] - e[i - 1]) / (t[i + 1] - t[i - 1]);
    if (eps > peak) peak = eps, tpeak = t[i];
    if (out) std::fprintf(out, "%.5f,%.8f,%.8f\n", t[i], e[i], eps);
  }
  if (out) std::fclose(out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("RESULT tgv1600 N=%d Cs=%.3f %s: %s, dissipation peak %.5f at t*=%.2f (DNS 0.0127 at ~9: %+.1f %%), "
              "E_k(end)=%.5f, wall %.0f s\n",
              N, a.cs, m.describe().c_str(), stable ? "stable" : "UNSTABLE", peak, tpeak, 100 * (peak / 0.0127 - 1),
              e.back(), wall);
  return stable ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "tgv1600") != 0) {
    std::fprintf(stderr, "usage: %s tgv1600 [--n N] [--u U] [--re Re] [--cs Cs] [--collision regularized|trt|bgk] "
                         "[--lattice d3q19|d3q27] [--tend T] [--sample dt] [--csv file]\n", argv[0]);
    return 2;
  }
  Args a;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--n") a.n = std::atoi(v.c_str());
    else if (k == "--u") a.u = std::atof(v.c_str());
    else if (k == "--re") a.re = std::atof(v.c_str());
    else if (k == "--cs") a.cs = std::atof(v.c_str());
    else if (k == "--tend") a.tend = std::atof(v.c_str());
    else if (k == "--sample") a.sample = std::atof(v.c_str());
    else if (k == "--collision") a.collision = v;
    else if (k == "--lattice") a.lattice = v;
    else if (k == "--csv") a.csv = v;
    else { std::fprintf(stderr, "unknown option %s\n", k.c_str()); return 2; }
  }
  return tgv1600(a);
}
