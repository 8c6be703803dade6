#include "view_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace legik::cli {

namespace {

// The log of an open-ended walk is emptied every this many gait seconds (WalkSimulation::
// forgetLog): the viewer reads only its last sample, and a walk left running must not fill
// the memory (a tick keeps about 1.6 kB, 500 a second).
constexpr double kLogSeconds = 30.0;
// Wall time of computing per frame beyond which the walk runs slower than asked: 25 ms, or as
// long as the last frame took to draw (a slow renderer, e.g. Mesa's llvmpipe, leaves the walk
// half the time rather than a sliver of it).
constexpr double kComputePerFrame = 0.025;
// At most this much wall time is made up at once (after a stall, e.g. a window being dragged).
constexpr double kMaxWallStep = 0.5;
constexpr double kMaxSpeed = 64.0, kMinSpeed = 1.0 / 64.0;
// The velocity change (m/s) of the default shove: below the smallest push LittleDog survives
// (0.27 m/s, `legik robustness`), so a shove tests the recovery without ending the walk.
constexpr double kShoveVelocityChange = 0.2;

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char s[160];
  std::snprintf(s, sizeof s, fmt, a, b, c);
  return s;
}

// m, the farthest foot from the COG in the gait's footprint.
double footprintReach(const Gait& gait) {
  double reach = 0.0;
  for (const Eigen::Vector2d& r : gait.footprint()) reach = std::max(reach, r.norm());
  return reach;
}

}  // namespace

ViewSession::ViewSession(const RobotDescription& robot, const sim::WalkSettings& settings, const ViewSettings& view)
    : robot_(robot), settings_(settings), view_(view), speed_(std::clamp(view.speed, kMinSpeed, kMaxSpeed)),
      paused_(view.paused) {
  mjv_defaultCamera(&camera_);
  startWalk();
  // Tracking the base as `legik walk --video`'s camera does, from further away: the footholds
  // ahead in view.
  camera_.type = mjCAMERA_TRACKING;
  camera_.trackbodyid = walk_->mujoco().baseBody();
  camera_.distance = std::max(0.8, 5.0 * footprintReach(walk_->gait()));
  camera_.elevation = -30.0;
  camera_.azimuth = 120.0;
  const mjData* d = walk_->mujoco().mjDataPtr();
  for (int i = 0; i < 3; ++i) camera_.lookat[i] = d->subtree_com[3 * camera_.trackbodyid + i];
}

ViewSession::~ViewSession() = default;

void ViewSession::startWalk() {
  renderer_.reset();  // bound to the previous walk's model
  walk_ = std::make_unique<sim::WalkSimulation>(robot_, settings_);
  // The viewer's walk is open-ended, so that the keys can steer it: the paper's walk (no
  // commands, no goal) starts at its command, stride / period forward, and walks on.
  if (!settings_.commanded()) walk_->setCommand({settings_.gait.stride / settings_.pattern.period, 0.0, 0.0});
  walk_->settle();
  initial_command_ = walk_->gait().commandTarget();
  // One key press: a quarter of what the gait can walk, its largest step per cycle over the
  // period (forward, sideways; the turn whose farthest foot moves that much, as the goal law's).
  const Gait& gait = walk_->gait();
  const double period = gait.pattern().period, max_step = gait.settings().max_step;
  const double reach = footprintReach(gait);
  steps_.limit.vx = steps_.limit.vy = max_step / period;
  steps_.limit.wz = 2.0 * std::asin(std::min(1.0, 0.5 * max_step / std::max(reach, 1e-9))) / period;
  steps_.step = {steps_.limit.vx / 4, steps_.limit.vy / 4, steps_.limit.wz / 4};
  steered_ = false;
  sent_.clear();
  steer_pending_ = false;
  ended_ = false;
  budget_ = 0.0;
  last_shove_time_ = -1.0;
  mark_gait_time_ = walk_->time();
  mark_wall_time_ = wall_time_;
}

void ViewSession::attachRenderer() {
  renderer_ = std::make_unique<sim::SceneRenderer>(walk_->mujoco().mjModelPtr(), sim::SceneRenderer::Buffer::Window);
}

void ViewSession::pressDueKeys() {
  // Gait time stands still while paused: a scripted pause lasts until the script's next key.
  while (next_key_ < view_.keys.size() && (view_.keys[next_key_].time <= walk_->time() || paused_) && !quit_)
    press(view_.keys[next_key_++].action);
  flushCommand();
}

void ViewSession::flushCommand() {
  if (!steer_pending_) return;
  steer_pending_ = false;
  walk_->setCommand(steer_);
  sent_.push_back({walk_->time(), steer_});
}

void ViewSession::advance(double wall_dt) {
  wall_time_ += wall_dt;
  if (wall_time_ - mark_wall_time_ >= 0.5) {
    measured_speed_ = (walk_->time() - mark_gait_time_) / (wall_time_ - mark_wall_time_);
    mark_gait_time_ = walk_->time();
    mark_wall_time_ = wall_time_;
  }
  pressDueKeys();
  if (paused_ || ended_ || quit_) {
    budget_ = 0.0;
    return;
  }
  budget_ += std::min(wall_dt, kMaxWallStep) * speed_;
  const double tick = 1.0 / settings_.control_rate;
  const size_t log_limit = static_cast<size_t>(kLogSeconds * settings_.control_rate);
  const auto start = std::chrono::steady_clock::now();
  while (budget_ >= tick && !paused_ && !ended_ && !quit_ && !stopped()) {
    if (walk_->log().size() >= log_limit) walk_->forgetLog();
    if (!walk_->tick()) {
      ended_ = true;
      break;
    }
    budget_ -= tick;
    pressDueKeys();
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
        std::max(kComputePerFrame, last_draw_seconds_))
      break;
  }
  // What could not be computed in time is dropped, not caught up later in a burst.
  budget_ = std::min(budget_, tick);
}

void ViewSession::press(ViewAction action) {
  if (action == ViewAction::None) return;
  ++keys_pressed_;
  if (isCommandAction(action)) {
    if (ended_) return;
    // Keys pressed at one instant (a script's, or several in one frame) send one command, their
    // sum, before the next tick (flushCommand): the walk sees what a timeline of the same
    // commands would give it (a gait may treat one large change otherwise than several small ones).
    steer_ = stepCommand(steer_pending_ ? steer_ : walk_->gait().commandTarget(), action, steps_);
    steer_pending_ = true;
    if (!steered_) walk_->setEndTime(std::numeric_limits<double>::infinity());  // steered: open-ended
    steered_ = true;
    return;
  }
  switch (action) {
    case ViewAction::Pause: paused_ = !paused_; break;
    case ViewAction::Faster: speed_ = std::min(2.0 * speed_, kMaxSpeed); break;
    case ViewAction::Slower: speed_ = std::max(0.5 * speed_, kMinSpeed); break;
    case ViewAction::Shove: shove(); break;
    case ViewAction::Restart: {
      const bool had_renderer = renderer_ != nullptr;
      ++restarts_;
      startWalk();
      if (had_renderer) attachRenderer();
      break;
    }
    case ViewAction::Follow: camera_.type = camera_.type == mjCAMERA_TRACKING ? mjCAMERA_FREE : mjCAMERA_TRACKING; break;
    case ViewAction::Overlays: show_overlays_ = !show_overlays_; break;
    case ViewAction::Help: show_help_ = !show_help_; break;
    case ViewAction::Quit: quit_ = true; break;
    default: break;
  }
}

void ViewSession::shove() {
  if (ended_) return;
  // Away from the camera: its viewing direction in the floor plane (the robot's heading when
  // the camera looks straight down).
  Eigen::Vector2d direction;
  if (renderer_) {
    const mjvGLCamera c = mjv_averageCamera(&renderer_->scene().camera[0], &renderer_->scene().camera[1]);
    direction = Eigen::Vector2d(c.forward[0], c.forward[1]);
  } else {
    const double az = camera_.azimuth * std::numbers::pi / 180.0;
    direction = Eigen::Vector2d(std::cos(az), std::sin(az));
  }
  if (direction.norm() < 1e-3) {
    const double yaw = walk_->gait().heading().yaw;
    direction = Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  }
  direction.normalize();
  const double force = view_.shove_force > 0.0
                           ? view_.shove_force
                           : walk_->model().totalMass() * kShoveVelocityChange / view_.shove_duration;
  last_shove_ = Eigen::Vector3d(force * direction.x(), force * direction.y(), 0.0);
  last_shove_time_ = walk_->time();
  walk_->push(last_shove_, view_.shove_duration);
  ++shoves_;
}

void ViewSession::key(int glfw_key, bool repeat) {
  const ViewAction action = actionOfKey(glfw_key);
  if (repeat && !isCommandAction(action)) return;  // holding a command key keeps stepping
  press(action);
}

void ViewSession::mouseButtons(bool left, bool middle, bool right, double x, double y) {
  left_ = left;
  middle_ = middle;
  right_ = right;
  last_x_ = x;
  last_y_ = y;
}

void ViewSession::mouseMove(double x, double y, bool shift, int window_height) {
  const double dx = x - last_x_, dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if ((!left_ && !middle_ && !right_) || !renderer_ || window_height <= 0) return;
  // MuJoCo's viewer's bindings: right drag moves, left drag rotates, middle drag zooms; with
  // shift, the moves and rotations about the horizontal plane.
  const int action = right_ ? (shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V)
                     : left_ ? (shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V)
                             : mjMOUSE_ZOOM;
  mjv_moveCamera(renderer_->model(), action, dx / window_height, dy / window_height, &renderer_->scene(), &camera_);
}

void ViewSession::scroll(double dy) {
  if (renderer_) mjv_moveCamera(renderer_->model(), mjMOUSE_ZOOM, 0.0, -0.05 * dy, &renderer_->scene(), &camera_);
}

void ViewSession::draw(const mjrRect& viewport) {
  const auto start = std::chrono::steady_clock::now();
  renderer_->update(walk_->mujoco().mjDataPtr(), camera_);
  const sim::WalkOverlayState state = sim::walkOverlayState(*walk_);
  if (show_overlays_) sim::addWalkOverlays(*walk_, state, overlays_, renderer_->scene());
  renderer_->render(viewport);
  drawPanel(viewport, state);
  mjr_finish();  // the frame's time includes the GPU's (glFinish)
  last_draw_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  draw_seconds_ += last_draw_seconds_;
  ++frames_;
}

void ViewSession::readFrame(const mjrRect& viewport, std::vector<unsigned char>& with_robot,
                            std::vector<unsigned char>& without_robot) {
  renderer_->readPixels(viewport, with_robot);
  // The same scene (camera, overlays) without the geoms of the robot's bodies.
  mjvScene& scene = renderer_->scene();
  const mjModel* m = renderer_->model();
  int kept = 0;
  for (int i = 0; i < scene.ngeom; ++i) {
    const mjvGeom& g = scene.geoms[i];
    const bool robot = g.objtype == mjOBJ_GEOM && g.objid >= 0 && m->geom_bodyid[g.objid] != 0;
    if (!robot) scene.geoms[kept++] = g;
  }
  scene.ngeom = kept;
  renderer_->render(viewport);
  drawPanel(viewport, sim::walkOverlayState(*walk_));
  renderer_->readPixels(viewport, without_robot);
}

void ViewSession::drawPanel(const mjrRect& viewport, const sim::WalkOverlayState& state) {
  const sim::WalkSimulation& w = *walk_;
  const mjrContext& con = renderer_->context();
  const VelocityCommand target = w.gait().commandTarget(), blended = w.gait().command();
  std::string titles = "time\nrobot\ncontroller\ncommand\n\nspeed\nmargin\nclock", values;
  values += format("%.2f s", w.time()) + "\n";
  values += w.robot().name + ", " + std::to_string(w.legCount()) + " legs, " + w.gait().pattern().name + " gait\n";
  values += std::string(toString(w.settings().controller.method)) + ", " + sim::toString(w.settings().control) + " control\n";
  values += format("vx %+.3f  vy %+.3f m/s  wz %+.3f rad/s (target)", target.vx, target.vy, target.wz) + "\n";
  values += format("vx %+.3f  vy %+.3f m/s  wz %+.3f rad/s (blended)", blended.vx, blended.vy, blended.wz) + "\n";
  if (w.log().empty()) values += "-\n";
  else {
    const Eigen::Vector3d& v = w.log().back().base_twist;
    values += format("vx %+.3f  vy %+.3f m/s  wz %+.3f rad/s (base)", v.x(), v.y(), v.z()) + "\n";
  }
  values += std::isfinite(state.margin) ? format("%.1f mm (COG to support polygon)", 1e3 * state.margin) + "\n"
                                        : std::string("no foot down\n");
  if (w.fallen()) values += format("fell at %.2f s: r restarts", w.time());
  else if (ended_) values += "the walk ended: r restarts";
  else if (paused_) values += "paused (space)";
  else values += format("x%g asked, x%.2f running", speed_, measured_speed_);
  if (last_shove_time_ >= 0.0) {
    titles += "\nshove";
    values += '\n';
    values += format("%.1f N for %.2f s at %.2f s", last_shove_.norm(), view_.shove_duration, last_shove_time_);
  }
  if (!show_help_) {
    titles += "\nkeys";
    values += "\nh shows them";
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, titles.c_str(), values.c_str(), &con);
  if (show_help_)
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport,
                "up, down\nleft, right\nq, e\ns\nspace\n+, -\np\nr\nf\no\nh\nmouse\n\nesc",
                "forward, back\nsideways\nturn left, right\nstop\npause\nfaster, slower\nshove (away from the camera)\n"
                "restart\nfollow the robot or not\noverlays\nthis help\nleft drag rotates, right drag moves,\n"
                "scroll zooms (shift: horizontal)\nquit",
                &con);
  if (show_overlays_)
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, "discs\ngreen\nred\nyellow\nblue",
                "planned footholds (by leg; opaque: the swing)\nsupport polygon\nCOG and its ground point\nCOG plan\n"
                "ZMP reference",
                &con);
}

}  // namespace legik::cli
