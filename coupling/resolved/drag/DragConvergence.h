#pragma once
// When the drag of a calibration run has settled, and its mean with an uncertainty.
// The signal (one value per fluid step, after the transient) feeds two rules; the first that holds
// stops the run:
//   steady:     two consecutive windows of w steps have means within tol (the rule for a steady
//               wake; w is the settling time of the flow near the sphere);
//   stationary: the batches of b steps since the transient (b < w, longer than the correlation
//               time of a shedding wake; at least 2 m of them) have a grand mean whose standard
//               error, by the method of batch means (Law & Kelton, "Simulation Modeling and
//               Analysis", 3rd ed. 2000, Sec. 9.5.3), is at most tol |mean|, and an older and a
//               newer half that differ by at most three standard errors of that difference; a
//               larger difference is a drift left by the transient, and the older half is dropped.
// An unsteady wake (Re > 270 for a sphere, Johnson & Patel 1999, J. Fluid Mech. 378, 19) never
// meets the steady rule to 0.2 %, but its mean is as well defined as a steady one.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace ballast::coupling {

enum class DragRule { None, Steady, Stationary };
inline const char* dragRuleName(DragRule r) {
  return r == DragRule::Steady ? "steady" : r == DragRule::Stationary ? "stationary" : "none";
}

class DragConvergence {
 public:
  // window, batch: lengths in samples (batch <= window); halfBatches: m; tolerance: relative.
  DragConvergence(long window, long batch, int halfBatches, double tolerance)
      : window_(window), batch_(std::min(batch, window)), m_(halfBatches), tol_(tolerance) {}

  // Adds one sample; with countsForStop false (the transient) it is averaged but cannot stop the
  // run. Returns true once a rule holds (mean(), uncertainty() and rule() then give the result).
  bool add(double x, bool countsForStop) {
    lastBatch_ = std::numeric_limits<double>::quiet_NaN();
    windowSum_ += x, batchSum_ += x;
    ++windowCount_, ++batchCount_;
    if (rule_ == DragRule::None) {
      allSum_ += x, ++allCount_;
      if (countsForStop) afterSum_ += x, ++afterCount_;
    }
    if (batchCount_ == batch_) closeBatch(countsForStop);
    if (windowCount_ == window_) closeWindow(countsForStop);
    return rule_ != DragRule::None;
  }

  DragRule rule() const { return rule_; }
  // The mean of the batch the last add() closed, else NaN.
  double closedBatch() const { return lastBatch_; }
  // The converged mean; with no rule met, the mean of the samples since the transient (of all of
  // them while still in it).
  double mean() const {
    if (rule_ != DragRule::None) return mean_;
    return afterCount_ > 0 ? afterSum_ / double(afterCount_) : allSum_ / double(std::max(1L, allCount_));
  }
  // Relative uncertainty of mean(): the steady rule's window-to-window change, or the batch-means
  // standard error over |mean|; NaN with no rule met.
  double uncertainty() const { return rule_ != DragRule::None ? uncertainty_ : std::numeric_limits<double>::quiet_NaN(); }

 private:
  void closeWindow(bool countsForStop) {
    const double m = windowSum_ / double(window_);
    windowSum_ = 0.0, windowCount_ = 0;
    if (rule_ != DragRule::None) return;
    const double change = std::abs(m - previousWindow_) / std::abs(m);
    if (countsForStop && hasWindow_ && change < tol_) rule_ = DragRule::Steady;
    previousWindow_ = m, hasWindow_ = true;
    mean_ = m, uncertainty_ = change;
  }

  // The batches since the transient, halved into an older and a newer set of k >= m each (the
  // oldest one left out when their number is odd). A drift between the halves drops the older one.
  void closeBatch(bool countsForStop) {
    const double b = lastBatch_ = batchSum_ / double(batch_);
    batchSum_ = 0.0, batchCount_ = 0;
    if (rule_ != DragRule::None || !countsForStop) return;
    batches_.push_back(b);
    const int k = int(batches_.size()) / 2, from = int(batches_.size()) - 2 * k;
    if (k < m_) return;
    const Stats all = stats(from, from + 2 * k), older = stats(from, from + k), newer = stats(from + k, from + 2 * k);
    const double drift = std::abs(newer.mean - older.mean);
    const double driftError = std::sqrt(older.sem * older.sem + newer.sem * newer.sem);
    if (drift > 3.0 * driftError) {
      batches_.erase(batches_.begin(), batches_.begin() + from + k);
      return;
    }
    if (all.sem <= tol_ * std::abs(all.mean)) {
      rule_ = DragRule::Stationary;
      mean_ = all.mean, uncertainty_ = all.sem / std::abs(all.mean);
    }
  }

  struct Stats { double mean, sem; };  // mean and its standard error
  Stats stats(int from, int to) const {
    const int k = to - from;
    double s = 0.0;
    for (int i = from; i < to; ++i) s += batches_[std::size_t(i)];
    const double mean = s / k;
    double v = 0.0;
    for (int i = from; i < to; ++i) v += (batches_[std::size_t(i)] - mean) * (batches_[std::size_t(i)] - mean);
    return {mean, std::sqrt(v / (k - 1) / k)};
  }

  long window_, batch_;
  int m_;
  double tol_;
  double windowSum_ = 0.0, batchSum_ = 0.0, allSum_ = 0.0, afterSum_ = 0.0;
  long windowCount_ = 0, batchCount_ = 0, allCount_ = 0, afterCount_ = 0;
  double previousWindow_ = 0.0;
  bool hasWindow_ = false;
  std::vector<double> batches_;
  DragRule rule_ = DragRule::None;
  double mean_ = 0.0, uncertainty_ = 0.0, lastBatch_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace ballast::coupling
