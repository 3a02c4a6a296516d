#include "coupling/unresolved/mapping/SphereCellOverlap.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ballast::coupling {
namespace {

// Antiderivative of s(x) = sqrt(r^2 - x^2) on [-r, r]. Differences of squares are written
// (r - x)(r + x): with FMA contraction r*r - x*x is a rounding error, not 0, at x = r, and its
// square root (1e-8) would be visible.
double S(double r, double x) {
  x = std::clamp(x, -r, r);
  return 0.5 * (x * std::sqrt(std::max((r - x) * (r + x), 0.0)) + r * r * std::asin(x / r));
}

// Integral over [x0, min(x1, a)] of k s(x) + b, given Sa = S(a), Sx0 = S(x0), Sx1 = S(x1).
double piece(double a, double Sa, double x0, double Sx0, double x1, double Sx1, double k, double b) {
  const double hi = std::min(x1, a);
  if (hi <= x0) return 0.0;
  return k * ((a < x1 ? Sa : Sx1) - Sx0) + b * (hi - x0);
}

// Half the chord of the circle at height b (|b| < r), where the line y = b meets it: x = +-xb.
double halfChord(double r, double b) { return b > -r && b < r ? std::sqrt((r - b) * (r + b)) : 0.0; }

// Area of the disk inside the quadrant {x <= a, y <= b}, from the antiderivative at a and at the
// chord ends: Sa = S(a), Sxb = S(xb) with xb = halfChord(r, b), Sr = S(r) (S is odd). A grid of
// corners (a_i, b_j) needs S at its a_i and xb_j only, not six values per corner (ballCellVolumes).
double quadrantArea(double r, double a, double Sa, double b, double xb, double Sxb, double Sr) {
  if (a <= -r || b <= -r) return 0.0;
  a = std::min(a, r);
  if (b >= r) return piece(a, Sa, -r, -Sr, r, Sr, 2.0, 0.0);
  // For |x| < xb the column is cut at y = b (length s + b); outside it is whole when b > 0.
  double area = piece(a, Sa, -xb, -Sxb, xb, Sxb, 1.0, b);
  if (b > 0.0) area += piece(a, Sa, -r, -Sr, -xb, -Sxb, 2.0, 0.0) + piece(a, Sa, xb, Sxb, r, Sr, 2.0, 0.0);
  return area;
}

double quadrantArea(double r, double a, double b) {
  const double xb = halfChord(r, b);
  return quadrantArea(r, a, S(r, a), b, xb, S(r, xb), S(r, r));
}

// Gauss-Legendre nodes and weights on [-1, 1], 12 points (symmetric half; Abramowitz & Stegun
// Table 25.4).
constexpr int kNodes = 12;
constexpr double kX[6] = {0.1252334085114689, 0.3678314989981802, 0.5873179542866175,
                          0.7699026741943047, 0.9041172563704749, 0.9815606342467192};
constexpr double kW[6] = {0.2491470458134029, 0.2334925365383546, 0.2031674267230658,
                          0.1600783285433463, 0.1069393259953182, 0.0471753363865085};

// Integral of f over [a, b] by Gauss-Legendre on pieces no longer than 0.35 rad (the nearest
// complex singularity of the slice area, at r = 0, can lie just beyond an end). A singular end
// gets the cosine map phi - a ~ t^2 (zero slope), which makes (phi - a)^(3/2) analytic in t.
template <class F>
double integrate(const F& f, double a, double b, bool singularA, bool singularB) {
  const int pieces = int(std::ceil((b - a) / 0.35));
  const double L = (b - a) / pieces, q = 0.5 * M_PI;
  double sum = 0.0;
  for (int p = 0; p < pieces; ++p) {
    const double pa = a + p * L, pb = pa + L;
    const bool sa = singularA && p == 0, sb = singularB && p == pieces - 1;
    for (int n = 0; n < kNodes / 2; ++n)
      for (double t : {-kX[n], kX[n]}) {
        double phi, jac;
        if (sa && sb) {
          phi = pa + 0.5 * L * (1.0 - std::cos(q * (t + 1.0)));
          jac = 0.5 * L * q * std::sin(q * (t + 1.0));
        } else if (sa) {
          phi = pa + L * (1.0 - std::cos(0.5 * q * (t + 1.0)));
          jac = 0.5 * L * q * std::sin(0.5 * q * (t + 1.0));
        } else if (sb) {
          phi = pb - L * (1.0 - std::cos(0.5 * q * (1.0 - t)));
          jac = 0.5 * L * q * std::sin(0.5 * q * (1.0 - t));
        } else {
          phi = pa + 0.5 * L * (t + 1.0);
          jac = 0.5 * L;
        }
        sum += kW[n] * f(phi) * jac;
      }
  }
  return sum;
}

// Squared distances from the centre c to the nearest and the farthest point of the box [lo, hi]:
// they decide the trivial cases (ball misses the box, box inside the ball).
struct Reach {
  double near2 = 0.0, far2 = 0.0;
};
Reach reach(const std::array<double, 3>& c, const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  Reach r;
  for (int a = 0; a < 3; ++a) {
    const double x0 = lo[a] - c[a], x1 = hi[a] - c[a];
    const double n = std::max({x0, -x1, 0.0}), f = std::max(std::abs(x0), std::abs(x1));
    r.near2 += n * n;
    r.far2 += f * f;
  }
  return r;
}

}  // namespace

double diskRectangleArea(double r, double x0, double x1, double y0, double y1) {
  if (r <= 0.0 || x1 <= x0 || y1 <= y0) return 0.0;
  const double a = quadrantArea(r, x1, y1) - quadrantArea(r, x0, y1) - quadrantArea(r, x1, y0) + quadrantArea(r, x0, y0);
  return std::clamp(a, 0.0, std::min(M_PI * r * r, (x1 - x0) * (y1 - y0)));
}

double sphereBoxVolume(const std::array<double, 3>& c, double R, const std::array<double, 3>& lo,
                       const std::array<double, 3>& hi) {
  const Reach r = reach(c, lo, hi);
  if (r.near2 >= R * R) return 0.0;
  if (r.far2 <= R * R) return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  double x[3][2];  // the box relative to the centre
  for (int a = 0; a < 3; ++a) x[a][0] = lo[a] - c[a], x[a][1] = hi[a] - c[a];

  const double za = std::max(x[2][0], -R), zb = std::min(x[2][1], R);
  // Break points: heights where r(z) equals the distance to an edge line or a corner (singular
  // end points); the box faces and the poles bound the range (regular end points).
  struct Break {
    double z;
    bool singular;
  };
  std::vector<Break> z{{za, false}, {zb, false}};
  auto addRadius = [&](double d) {
    if (d >= R) return;
    const double h = std::sqrt((R - d) * (R + d));
    for (double zz : {-h, h})
      if (zz > za && zz < zb) z.push_back({zz, true});
  };
  for (int a = 0; a < 2; ++a)
    for (int s = 0; s < 2; ++s) addRadius(std::abs(x[a][s]));
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) addRadius(std::hypot(x[0][i], x[1][j]));
  std::sort(z.begin(), z.end(), [](const Break& p, const Break& q) { return p.z < q.z; });

  // Height z = R sin(phi): r = R cos(phi) is then analytic in phi also near the poles, where
  // sqrt(R^2 - z^2) has its branch points.
  auto slice = [&](double phi) {  // A(z) dz/dphi
    const double r = R * std::cos(phi);
    return diskRectangleArea(r, x[0][0], x[0][1], x[1][0], x[1][1]) * r;
  };
  double volume = 0.0;
  for (std::size_t k = 0; k + 1 < z.size(); ++k) {
    const double pa = std::asin(std::clamp(z[k].z / R, -1.0, 1.0));
    const double pb = std::asin(std::clamp(z[k + 1].z / R, -1.0, 1.0));
    if (pb <= pa) continue;
    volume += integrate(slice, pa, pb, z[k].singular, z[k + 1].singular);
  }
  return volume;
}

void ballCellVolumes(const std::array<double, 3>& c, double R, const std::array<int, 3>& lo,
                     const std::array<int, 3>& hi, std::vector<double>& v) {
  const int nx = hi[0] - lo[0] + 1, ny = hi[1] - lo[1] + 1, nz = hi[2] - lo[2] + 1;
  v.assign(std::size_t(nx) * ny * nz, 0.0);
  // Gauss-Legendre, 16 points on [-1, 1] (symmetric half).
  static constexpr double gx[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                   0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
  static constexpr double gw[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                   0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
  std::vector<double> corner(std::size_t(nx + 1) * (ny + 1)), Sa(std::size_t(nx + 1));
  for (int k = 0; k < nz; ++k) {
    const double za = std::max(double(lo[2] + k) - c[2], -R), zb = std::min(double(lo[2] + k + 1) - c[2], R);
    if (!(zb > za)) continue;
    const double pa = std::asin(std::clamp(za / R, -1.0, 1.0)), pb = std::asin(std::clamp(zb / R, -1.0, 1.0));
    const double m = 0.5 * (pa + pb), h = 0.5 * (pb - pa);
    double* layer = v.data() + std::size_t(k) * nx * ny;
    for (int n = 0; n < 8; ++n)
      for (double t : {-gx[n], gx[n]}) {
        const double phi = m + h * t, r = R * std::cos(phi), w = gw[n] * h * r;  // dz = R cos(phi) dphi
        const double Sr = S(r, r);
        for (int i = 0; i <= nx; ++i) Sa[std::size_t(i)] = S(r, lo[0] + i - c[0]);
        for (int j = 0; j <= ny; ++j) {
          const double b = lo[1] + j - c[1], xb = halfChord(r, b), Sxb = S(r, xb);
          for (int i = 0; i <= nx; ++i)
            corner[std::size_t(j) * (nx + 1) + i] = quadrantArea(r, lo[0] + i - c[0], Sa[std::size_t(i)], b, xb, Sxb, Sr);
        }
        for (int j = 0; j < ny; ++j)
          for (int i = 0; i < nx; ++i) {
            const std::size_t a = std::size_t(j) * (nx + 1) + i, b = a + std::size_t(nx + 1);
            layer[std::size_t(j) * nx + i] += w * (corner[b + 1] - corner[b] - corner[a + 1] + corner[a]);
          }
      }
  }
  // Cells wholly inside or outside are exact.
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::array<double, 3> cell{double(lo[0] + i), double(lo[1] + j), double(lo[2] + k)};
        const Reach r = reach(c, cell, {cell[0] + 1.0, cell[1] + 1.0, cell[2] + 1.0});
        double& x = v[(std::size_t(k) * ny + j) * nx + i];
        if (r.near2 >= R * R) x = 0.0;
        else if (r.far2 <= R * R) x = 1.0;
        else x = std::clamp(x, 0.0, 1.0);
      }
}

}  // namespace ballast::coupling
