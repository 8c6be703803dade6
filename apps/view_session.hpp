// A live walk in `legik view`: the WalkSimulation stepped tick by tick against the wall clock
// (times a speed factor, pausable), the camera moved by the mouse as in MuJoCo's own viewer or
// following the robot, the keys' actions (view_keys.hpp), and each frame drawn: MuJoCo's scene,
// the walk's overlays (walk_overlays.hpp) and the text panel. The walk itself is the one
// `legik walk` runs (the same settings, the same class), steered through its program API:
// WalkSimulation::setCommand and push.
#pragma once

#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "legik/sim/scene_renderer.hpp"
#include "legik/sim/walk_overlays.hpp"
#include "legik/sim/walk_simulation.hpp"
#include "view_keys.hpp"
#include "view_window.hpp"

namespace legik::cli {

struct ViewSettings {
  double speed = 1.0;             // gait seconds per wall second
  bool paused = false;            // start paused
  double shove_force = 0.0;       // N; 0: the robot's mass × 0.2 m/s over the duration
  double shove_duration = 0.1;    // s, the robustness benchmark's push duration
  std::vector<ScriptedKey> keys;  // pressed at their gait times, as if typed (paused: at once)
  // Gait time at which the walk stops advancing (a scripted run's end: it then ends on the tick
  // that reaches it, whatever the frame rate).
  double stop_at = std::numeric_limits<double>::infinity();
};

class ViewSession : public ViewInput {
 public:
  // Makes and settles the walk; no GL yet (attachRenderer).
  ViewSession(const RobotDescription& robot, const sim::WalkSettings& settings, const ViewSettings& view);
  ~ViewSession() override;

  // With the window's GL context current: MuJoCo's rendering context for the walk's model.
  void attachRenderer();
  // Frees it (before the window's GL context goes).
  void detachRenderer() { renderer_.reset(); }
  // Steps the walk by `wall_dt` s of wall time × the speed factor (at most 0.1 s of wall time
  // at once, and at most ~25 ms of computing per call: beyond that the walk runs slower than
  // asked, and the panel says so); presses the scripted keys that fall due.
  void advance(double wall_dt);
  // The frame: scene, overlays, panel, into `viewport` of the current framebuffer.
  void draw(const mjrRect& viewport);
  // The last drawn frame's pixels (RGB, rows bottom-up) and again without the robot's geoms
  // (the same camera and overlays), for the screenshot test; call right after draw().
  void readFrame(const mjrRect& viewport, std::vector<unsigned char>& with_robot, std::vector<unsigned char>& without_robot);

  // What a key does (the window's key callback and the script both come here).
  void press(ViewAction action);
  // ViewInput
  void key(int glfw_key, bool repeat) override;
  void mouseButtons(bool left, bool middle, bool right, double x, double y) override;
  void mouseMove(double x, double y, bool shift, int window_height) override;
  void scroll(double dy) override;

  bool quitRequested() const { return quit_; }
  bool ended() const { return ended_; }
  // The walk reached ViewSettings::stop_at, or a script paused it after its last key.
  bool stopped() const {
    return walk_->time() >= view_.stop_at || (paused_ && !view_.keys.empty() && next_key_ >= view_.keys.size());
  }
  const sim::WalkSimulation& walk() const { return *walk_; }
  const mjvScene& scene() const { return renderer_->scene(); }
  const CommandKeySteps& commandSteps() const { return steps_; }
  const VelocityCommand& initialCommand() const { return initial_command_; }
  // Every command the keys sent since the start (or the last restart), at its gait time.
  struct SentCommand {
    double time;
    VelocityCommand command;
  };
  const std::vector<SentCommand>& commandsSent() const { return sent_; }
  int keysPressed() const { return keys_pressed_; }
  int shoves() const { return shoves_; }
  int restarts() const { return restarts_; }
  long frames() const { return frames_; }
  // Mean wall time of drawing a frame (scene, overlays, panel, glFinish), s.
  double meanDrawSeconds() const { return frames_ > 0 ? draw_seconds_ / frames_ : 0.0; }
  double speed() const { return speed_; }
  double measuredSpeed() const { return measured_speed_; }

 private:
  void startWalk();
  void shove();
  void pressDueKeys();  // and flushCommand()
  void flushCommand();  // sends the command the keys pressed since the last tick set, if any
  void drawPanel(const mjrRect& viewport, const sim::WalkOverlayState& state);

  RobotDescription robot_;
  sim::WalkSettings settings_;
  ViewSettings view_;
  std::unique_ptr<sim::WalkSimulation> walk_;
  std::unique_ptr<sim::SceneRenderer> renderer_;
  mjvCamera camera_;
  sim::WalkOverlayOptions overlays_;
  bool show_overlays_ = true, show_help_ = false;
  CommandKeySteps steps_;
  VelocityCommand initial_command_;
  bool steered_ = false;  // a command key was pressed since the start
  std::vector<SentCommand> sent_;
  bool steer_pending_ = false;  // keys set steer_ since the last flushCommand()
  VelocityCommand steer_;
  double speed_ = 1.0, budget_ = 0.0;
  bool paused_ = false, ended_ = false, quit_ = false;
  size_t next_key_ = 0;
  int keys_pressed_ = 0, shoves_ = 0, restarts_ = 0;
  long frames_ = 0;
  double last_draw_seconds_ = 0.0, draw_seconds_ = 0.0;
  double last_shove_time_ = -1.0;
  Eigen::Vector3d last_shove_ = Eigen::Vector3d::Zero();
  // The measured speed factor: gait time over wall time since the mark.
  double measured_speed_ = 0.0, mark_gait_time_ = 0.0, mark_wall_time_ = 0.0, wall_time_ = 0.0;
  // The mouse (MuJoCo's viewer's bindings).
  bool left_ = false, middle_ = false, right_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
};

}  // namespace legik::cli
