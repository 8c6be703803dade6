#include "legik/locomotion/task_feedback.hpp"

namespace legik {

const char* toString(ControlLevel level) { return level == ControlLevel::Velocity ? "velocity" : "acceleration"; }

}  // namespace legik
