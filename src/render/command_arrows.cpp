#include "command_arrows.hpp"

#include <algorithm>
#include <cmath>

namespace gaplan::arrows {

Vec2 commandVelocity(const Scenario& s, const RecordedStep& st) {
  if (s.robot.model == RobotModel::kHolonomic) return st.command.velocity;
  const double a = st.heading + 0.5 * st.command.w * s.time_step;
  return Vec2{std::cos(a), std::sin(a)} * st.command.v;
}

int stride(const Scenario& s) {
  // 1e-9: a second of exactly k steps is k steps, not k + 1.
  const double per_arrow = s.time_step > 0 ? std::ceil(kSeconds / s.time_step - 1e-9) : 1.0;
  return std::max(kEvery, static_cast<int>(std::min(per_arrow, 1e6)));
}

namespace {

bool sharp(Vec2 before, Vec2 now, double top_speed) {
  const double a = norm(before), b = norm(now);
  if (std::abs(b - a) > kSharpSpeed * top_speed) return true;
  const double moving = kMoving * top_speed;
  return a >= moving && b >= moving && dot(before, now) < std::cos(kSharpTurn) * a * b;
}

}  // namespace

std::vector<int> commandSteps(const Scenario& s, const Recording& rec) {
  const int n = static_cast<int>(rec.steps.size()), every = stride(s);
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(n / every + 1));
  Vec2 before;
  for (int k = 0; k < n; ++k) {
    const Vec2 v = commandVelocity(s, rec.steps[static_cast<std::size_t>(k)]);
    if (k % every == 0 || sharp(before, v, s.robot.max_speed)) out.push_back(k);
    before = v;
  }
  return out;
}

}  // namespace gaplan::arrows
