#include "gaplan/world/contact.hpp"

#include <algorithm>

#include "gaplan/geometry/sweep.hpp"

namespace gaplan {

StepContact stepContact(const Obstacle& o, const World& w, Vec2 from, Vec2 to, double t, double dt,
                        double reach, bool in_contact_before, std::vector<double>& breaks, bool gaps) {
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
  breaks.push_back(b);
  bool cur = in_contact_before && a == t;
  for (std::size_t q = 1; q < breaks.size(); ++q) {
    const double ta = breaks[q - 1], tb = breaks[q];
    const Vec2 ra = from + (to - from) * ((ta - t) / dt);
    const Vec2 rb = from + (to - from) * ((tb - t) / dt);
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
