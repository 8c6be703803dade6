// Whether a gait's swing stays within the legs' reach, checked before a walk is simulated, and
// the largest step the legs can take (the gait's command limit).
#pragma once

#include "legik/model/model.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::sim {

// Throws InvalidArgument ("impossible gait: a lift of 1e+308 m takes leg 'fl' to 1e+308 m from
// its hip, beyond its reach of 0.2 m") if a swing apex leaves a leg's reach. In the body
// frame a crawl moves a foot about ±3/4 stride around its stance position (half a stride of
// body advance plus the COG sway) and lifts it by lift_height at mid-swing; the apex is
// taken at the worse end of that excursion. The reach is the sum of the leg's segment
// lengths from its first joint (a leg's body chain up to the base) to the foot. `model` is
// robot.buildModel().
void requireSwingWithinReach(const RobotDescription& robot, const Model& model, double stride, double lift_height);

// The largest stride (m per cycle, a foothold's move from one cycle to the next) by the same
// rule in every horizontal direction: the least, over the legs and 32 directions ê, of the d
// with |apex ± (3/4) d ê| = 0.9 reach (a leg held off its straight, singular extension).
// Commands asking more are scaled down to it (GaitSettings::max_step).
double maxStride(const RobotDescription& robot, const Model& model, double lift_height);

}  // namespace legik::sim
