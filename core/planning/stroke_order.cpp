#include "core/planning/stroke_order.hpp"

#include <algorithm>
#include <limits>

namespace suiboku {
namespace {

Eigen::Vector2d head(const std::vector<StrokeEnds>& s, const OrderedStroke& o) {
  return o.reversed ? s[o.index].end : s[o.index].start;
}
Eigen::Vector2d tail(const std::vector<StrokeEnds>& s, const OrderedStroke& o) {
  return o.reversed ? s[o.index].start : s[o.index].end;
}

}  // namespace

std::vector<OrderedStroke> artist_order(std::size_t n) {
  std::vector<OrderedStroke> o(n);
  for (std::size_t i = 0; i < n; ++i) o[i] = {i, false};
  return o;
}

double travel_length(const std::vector<StrokeEnds>& s, const std::vector<OrderedStroke>& order,
                     const Eigen::Vector2d& home) {
  double total = 0.0;
  Eigen::Vector2d at = home;
  for (const OrderedStroke& o : order) {
    total += (head(s, o) - at).norm();
    at = tail(s, o);
  }
  return total;
}

std::vector<OrderedStroke> travel_order(const std::vector<StrokeEnds>& s,
                                        const Eigen::Vector2d& home, bool keep_direction) {
  const std::size_t n = s.size();
  std::vector<OrderedStroke> order;
  std::vector<char> used(n, 0);
  Eigen::Vector2d at = home;
  for (std::size_t k = 0; k < n; ++k) {
    double best = std::numeric_limits<double>::infinity();
    OrderedStroke pick;
    for (std::size_t i = 0; i < n; ++i) {
      if (used[i]) continue;
      for (const bool rev : {false, true}) {
        if (rev && keep_direction) continue;
        const double d = ((rev ? s[i].end : s[i].start) - at).norm();
        if (d < best) best = d, pick = {i, rev};
      }
    }
    used[pick.index] = 1;
    order.push_back(pick);
    at = tail(s, pick);
  }
  // 2-opt: reverse a run of the tour (and, when allowed, each stroke in it) if that shortens the
  // travel; repeat until nothing improves.
  bool improved = true;
  int passes = 0;
  while (improved && passes++ < 50) {
    improved = false;
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        if (keep_direction) continue;  // reversing a run would reverse its strokes
        const Eigen::Vector2d before = i == 0 ? home : tail(s, order[i - 1]);
        const double old_in = (head(s, order[i]) - before).norm();
        const double old_out = j + 1 < n ? (head(s, order[j + 1]) - tail(s, order[j])).norm() : 0.0;
        // After reversing i..j: before → (tail of j, now its head) … (head of i, now its tail) →
        // j+1.
        const double new_in = (tail(s, order[j]) - before).norm();
        const double new_out = j + 1 < n ? (head(s, order[j + 1]) - head(s, order[i])).norm() : 0.0;
        if (new_in + new_out < old_in + old_out - 1e-9) {
          std::reverse(order.begin() + static_cast<std::ptrdiff_t>(i),
                       order.begin() + static_cast<std::ptrdiff_t>(j) + 1);
          for (std::size_t k = i; k <= j; ++k) order[k].reversed = !order[k].reversed;
          improved = true;
        }
      }
  }
  return order;
}

}  // namespace suiboku
