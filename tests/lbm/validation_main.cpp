// lbm_validation: long validation runs of the fluid core that do not fit in CI.
// Usage:
//   lbm_validation tgv1600 [--n 128] [--u 0.1] [--re 1600] [--cs 0.1] [--collision regularized|trt|bgk]
//                          [--lattice d3q19|d3q27] [--tend 20] [--sample 0.1] [--csv out.csv]
// The set-up and the sampling are those of tgv1600.h (shared with the CI tests).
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

#include "tgv1600.h"

using namespace ballast::lbm;

namespace {

struct Args {
  int n = 128;
  double u = 0.1, re = 1600.0, cs = 0.1, tend = 20.0, sample = 0.1;
  std::string collision = "regularized", lattice = "d3q19", csv;
};

int tgv1600(const Args& a) {
  const int N = a.n;
  const double L = N / (2.0 * std::numbers::pi), U = a.u;
  FluidModel m;
  m.lattice = a.lattice == "d3q27" ? LatticeKind::D3Q27 : LatticeKind::D3Q19;
  m.collision = a.collision == "trt" ? CollisionKind::TRT
                : a.collision == "bgk" ? CollisionKind::BGK
                                       : CollisionKind::Regularized;
  m.les = a.cs > 0.0;
  m.smagorinsky = a.cs;
  const double nu = U * L / a.re, tc = L / U;  // tc: steps per convective time
  const long total = std::lround(a.tend * tc), every = std::max(1L, std::lround(a.sample * tc));
  std::printf("# TGV Re=%.0f N=%d U=%.4f nu=%.4e tau0=%.5f Cs=%.3f %s; %ld steps (%.1f per t*), sample every %ld\n",
              a.re, N, U, nu, 0.5 + 3 * nu, a.cs, m.describe().c_str(), total, tc, every);
  const auto t0 = std::chrono::steady_clock::now();
  const double cells = double(N) * N * N;
  const tgv::Result r = tgv::run(m, N, U, a.re, a.tend, a.sample, [&](long s, double t, double ek) {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("# t*=%7.3f E_k=%.6f  (%.0f s, %.2f MLUPS)\n", t, ek, wall, double(s) * cells / wall / 1e6);
    std::fflush(stdout);
  });
  if (r.instability) {
    const auto& bad = *r.instability;
    std::printf("# UNSTABLE after t* = %.3f: %s = %g at (%d,%d,%d)\n", r.t.empty() ? 0.0 : r.t.back(),
                bad.quantity.c_str(), bad.value, bad.cell[0], bad.cell[1], bad.cell[2]);
  }
  if (FILE* out = a.csv.empty() ? nullptr : std::fopen(a.csv.c_str(), "w")) {
    std::fprintf(out, "t,Ek,eps\n");
    for (std::size_t i = 0; i < r.t.size(); ++i) std::fprintf(out, "%.5f,%.8f,%.8f\n", r.t[i], r.ek[i], tgv::dissipation(r, i));
    std::fclose(out);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("RESULT tgv1600 N=%d Cs=%.3f %s: %s, dissipation peak %.5f at t*=%.2f (DNS 0.0127 at ~9: %+.1f %%), "
              "E_k(end)=%.5f, wall %.0f s\n",
              N, a.cs, m.describe().c_str(), r.instability ? "UNSTABLE" : "stable", r.peak, r.tPeak,
              100 * (r.peak / 0.0127 - 1), r.ek.empty() ? 0.0 : r.ek.back(), wall);
  return r.instability ? 1 : 0;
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
