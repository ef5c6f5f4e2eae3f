#include "gaplan/world/contact.hpp"

#include <algorithm>

#include "gaplan/geometry/sweep.hpp"

namespace gaplan {

StepContact stepContact(const Obstacle& o, const World& w, Vec2 from, Vec2 to, double t, double dt,
                        double reach, bool in_contact_before, std::vector<double>& breaks,
                        bool gaps) {
  const Vec2 points[2] = {from, to};
  return stepContact(o, w, points, 0.0, t, dt, reach, in_contact_before, breaks, gaps);
}

StepContact stepContact(const Obstacle& o, const World& w, std::span<const Vec2> points,
                        double inflate, double t, double dt, double reach, bool in_contact_before,
                        std::vector<double>& breaks, bool gaps) {
  StepContact c;
  double a = t, b = t + dt;
  if (o.tracked()) {
    a = std::max(a, o.track.front().t);
    b = std::min(b, o.track.back().t);
    if (a >= b) return c;
  }
  c.exists = true;
  breaks.clear();
  breaks.push_back(a);
  appendBreakpoints(o, w, a, b, breaks);
  // The polyline's corners break the relative motion too.
  const std::size_t n = points.size() - 1;
  if (n > 1) {
    for (std::size_t i = 1; i < n; ++i) {
      const double ti = t + dt * static_cast<double>(i) / static_cast<double>(n);
      if (ti > a && ti < b) breaks.push_back(ti);
    }
    std::sort(breaks.begin() + 1, breaks.end());
  }
  breaks.push_back(b);
  auto robotAt = [&](double tau) {
    const double u = (tau - t) / dt;
    if (n == 1) return points[0] + (points[1] - points[0]) * u;
    const double x = u * static_cast<double>(n);
    const std::size_t i = std::min(n - 1, static_cast<std::size_t>(std::max(0.0, std::floor(x))));
    return points[i] + (points[i + 1] - points[i]) * (x - static_cast<double>(i));
  };
  reach += inflate;
  bool cur = in_contact_before && a == t;
  for (std::size_t q = 1; q < breaks.size(); ++q) {
    const double ta = breaks[q - 1], tb = breaks[q];
    const Vec2 ra = robotAt(ta);
    const Vec2 rb = robotAt(tb);
    const Vec2 d0 = stateAt(o, w, ta)->p - ra, d1 = stateAt(o, w, tb)->p - rb;
    if (gaps) c.min_gap = std::min(c.min_gap, sweepMinDistance(d0, d1).distance - reach);
    if (const auto iv = sweepContact(d0, d1, reach)) {
      if (!cur || iv->lo > 0.0) ++c.episodes;
      cur = iv->hi >= 1.0;
      c.any = true;
    } else {
      cur = false;
    }
  }
  c.at_end = cur && b >= t + dt;  // a track that ends within the step ends the contact
  return c;
}

}  // namespace gaplan
