#include "legik/locomotion/gait_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"

namespace legik {
namespace {

[[noreturn]] void fail(std::string_view gait, const std::string& message) {
  throw InvalidArgument("gait '" + std::string(gait) + "': " + message);
}

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The phase p mod 1, in [0, 1).
double wrap(double p) {
  const double w = p - std::floor(p);
  return w >= 1.0 ? 0.0 : w;
}

// Each leg's side (0 left, 1 right: the sign of y) and its rank on its side from the front
// (0 frontmost, by decreasing x).
struct Layout {
  FixedVector<int, kMaxLegs> side, rank;
  int per_side[2] = {0, 0};
};

Layout layoutOf(Footprint footprint) {
  Layout l;
  const int n = static_cast<int>(footprint.size());
  l.side.resize(n);
  l.rank.resize(n);
  for (int i = 0; i < n; ++i) {
    l.side[i] = footprint[i].y() >= 0.0 ? 0 : 1;
    ++l.per_side[l.side[i]];
  }
  for (int i = 0; i < n; ++i) {
    int rank = 0;
    for (int j = 0; j < n; ++j)
      if (j != i && l.side[j] == l.side[i] &&
          (footprint[j].x() > footprint[i].x() || (footprint[j].x() == footprint[i].x() && j < i)))
        ++rank;
    l.rank[i] = rank;
  }
  return l;
}

// The group of the hind-right leg (the right side's last) swings first, as in the paper's crawl.
void hindRightFirst(const Layout& l, FixedVector<int, kMaxLegs>& group) {
  for (int i = 0; i < l.side.size(); ++i)
    if (l.side[i] == 1 && l.rank[i] == l.per_side[1] - 1 && group[i] != 0) {
      for (int& g : group) g = 1 - g;
      return;
    }
}

}  // namespace

int GaitPattern::minimumStanceLegs() const {
  const int n = legCount();
  int fewest = n;
  // The most legs are in the air just after some leg lifts off.
  for (int i = 0; i < n; ++i) {
    int swinging = 0;
    for (int j = 0; j < n; ++j)
      if (wrap(lift_off[i] - lift_off[j]) < swing[j]) ++swinging;
    fewest = std::min(fewest, n - swinging);
  }
  return fewest;
}

GaitPattern oneLegAtATime(std::string name, double period, std::span<const int> order, double swing_fraction) {
  GaitPattern g;
  g.name = std::move(name);
  g.period = period;
  const int n = static_cast<int>(order.size());
  if (n < 1 || n > kMaxLegs) fail(g.name, "needs 1 to " + std::to_string(kMaxLegs) + " legs, got " + std::to_string(n));
  g.lift_off.resize(n, -1.0);
  g.swing.resize(n, swing_fraction / n);
  for (int k = 0; k < n; ++k) {
    const int leg = order[k];
    if (leg < 0 || leg >= n || g.lift_off[leg] >= 0.0) {
      std::ostringstream os;
      os << "the swing order must be a permutation of the " << n << " legs, got {";
      for (int j = 0; j < n; ++j) os << (j ? ", " : "") << order[j];
      os << "}";
      fail(g.name, os.str());
    }
    g.lift_off[leg] = (k + 1.0 - swing_fraction) / n;
  }
  return g;
}

GaitPattern twoGroups(std::string name, double period, std::span<const int> group, double swing_share) {
  GaitPattern g;
  g.name = std::move(name);
  g.period = period;
  const int n = static_cast<int>(group.size());
  g.lift_off.resize(n);
  g.swing.resize(n, swing_share);
  for (int i = 0; i < n; ++i) g.lift_off[i] = wrap(0.5 * group[i] + (0.5 - swing_share));
  return g;
}

const std::vector<std::string>& gaitPresetNames() {
  static const std::vector<std::string> names = {"crawl", "wave", "walking_trot", "trot", "pace",
                                                 "bound", "tripod", "walk",  "stand"};
  return names;
}

GaitPattern gaitPreset(std::string_view name, double period, Footprint footprint, std::span<const int> order,
                       double swing_fraction) {
  const int n = static_cast<int>(footprint.size());
  if (n < 1 || n > kMaxLegs) fail(name, "needs 1 to " + std::to_string(kMaxLegs) + " legs, got " + std::to_string(n));
  if (name == "crawl" || name == "wave") return oneLegAtATime(std::string(name), period, order, swing_fraction);
  if (name == "stand") {
    GaitPattern g;
    g.name = "stand";
    g.period = period;
    g.lift_off.resize(n, 0.0);
    g.swing.resize(n, 0.0);
    return g;
  }
  const Layout l = layoutOf(footprint);
  FixedVector<int, kMaxLegs> group(n, 0);
  double share = 0.5;
  if (name == "trot" || name == "walking_trot" || name == "pace" || name == "bound") {
    if (n != 4 || l.per_side[0] != 2 || l.per_side[1] != 2)
      fail(name, "needs four legs, two on each side, got " + std::to_string(l.per_side[0]) + " left and " +
                     std::to_string(l.per_side[1]) + " right");
    for (int i = 0; i < n; ++i)
      group[i] = name == "pace" ? l.side[i] : name == "bound" ? l.rank[i] : (l.side[i] + l.rank[i]) % 2;
    if (name == "walking_trot") share = 0.4;
  } else if (name == "walk") {
    // A biped's walk: the legs in turn, each in the air 0.4 of the cycle, so both stand between
    // (double support, 0.1 of the cycle twice) while the ZMP crosses from one sole to the other.
    if (n != 2 || l.per_side[0] != 1 || l.per_side[1] != 1)
      fail(name, "needs two legs, one on each side, got " + std::to_string(l.per_side[0]) + " left and " +
                     std::to_string(l.per_side[1]) + " right");
    for (int i = 0; i < n; ++i) group[i] = l.side[i];
    share = 0.4;
  } else if (name == "tripod") {
    if (n != 6 || l.per_side[0] != 3 || l.per_side[1] != 3)
      fail(name, "needs six legs, three on each side, got " + std::to_string(l.per_side[0]) + " left and " +
                     std::to_string(l.per_side[1]) + " right");
    for (int i = 0; i < n; ++i) group[i] = (l.side[i] + l.rank[i]) % 2;
    // Duty 0.6, as the walking trot: the static COG plan moves the COG only while every foot
    // is down, and at duty 0.5 there is no such time, so its reference stepped from one
    // triangle's hold to the next at every switch (37 mm on the hexapod, which fell).
    share = 0.4;
  } else {
    std::string known;
    for (const std::string& k : gaitPresetNames()) known += (known.empty() ? "" : ", ") + k;
    throw InvalidArgument("unknown gait '" + std::string(name) + "' (choose " + known + ")");
  }
  hindRightFirst(l, group);
  GaitPattern g = twoGroups(std::string(name), period, std::span<const int>(group.begin(), n), share);
  // The walk lifts its first foot at the cycle's start, the second at half: its double supports
  // end each half cycle. (Measured on the bipedbot, torque mode: lifting at 0.1 and 0.6 of the
  // cycle, as the quadrupeds' two-group gaits do, method 1 turned 60° and fell at 2.0 s; at 0 and
  // 0.5 both methods walk 10 cycles.)
  if (name == "walk")
    for (int i = 0; i < n; ++i) g.lift_off[i] = 0.5 * group[i];
  return g;
}

GaitPattern customGait(double period, std::span<const double> lift_off, std::span<const double> swing) {
  GaitPattern g;
  g.name = "custom";
  g.period = period;
  if (lift_off.size() != swing.size())
    fail(g.name, "needs as many swing shares as lift-off phases, got " + std::to_string(swing.size()) + " and " +
                     std::to_string(lift_off.size()));
  if (lift_off.size() > static_cast<std::size_t>(kMaxLegs))
    fail(g.name, "has " + std::to_string(lift_off.size()) + " legs, at most " + std::to_string(kMaxLegs));
  for (std::size_t i = 0; i < lift_off.size(); ++i) {
    g.lift_off.push_back(lift_off[i]);
    g.swing.push_back(swing[i]);
  }
  return g;
}

void validate(const GaitPattern& g) {
  if (!std::isfinite(g.period) || !(g.period > 0.0)) fail(g.name, "period must be finite and > 0, got " + str(g.period));
  if (g.period > bounds::max_gait_period)
    fail(g.name, "period " + str(g.period) + " s is beyond the " + str(bounds::max_gait_period) + " s any robot walks");
  const int n = g.legCount();
  if (n < 1 || n > kMaxLegs) fail(g.name, "needs 1 to " + std::to_string(kMaxLegs) + " legs, got " + std::to_string(n));
  if (g.swing.size() != n)
    fail(g.name, "has " + std::to_string(g.swing.size()) + " swing shares for " + std::to_string(n) + " legs");
  const bool stand = g.name == "stand";
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(g.lift_off[i]) || g.lift_off[i] < 0.0 || !(g.lift_off[i] < 1.0))
      fail(g.name, "leg " + std::to_string(i) + "'s lift-off phase must be in [0, 1), got " + str(g.lift_off[i]));
    const bool ok = stand ? g.swing[i] == 0.0 : std::isfinite(g.swing[i]) && g.swing[i] > 0.0 && g.swing[i] < 1.0;
    if (!ok) fail(g.name, "leg " + std::to_string(i) + "'s swing share must be in (0, 1), got " + str(g.swing[i]));
  }
}

}  // namespace legik
