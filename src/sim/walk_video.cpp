#include "legik/sim/walk_video.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

#include "legik/sim/offscreen_renderer.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {

namespace {

constexpr int kWidth = 1280, kHeight = 720, kFps = 30;

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

std::string rawInput() {
  return "-f rawvideo -pix_fmt rgb24 -s " + std::to_string(kWidth) + "x" + std::to_string(kHeight);
}

// Writing to an ffmpeg that has exited must fail with EPIPE, not kill the process.
class IgnoreSigpipe {
 public:
  IgnoreSigpipe() { previous_ = signal(SIGPIPE, SIG_IGN); }
  ~IgnoreSigpipe() { signal(SIGPIPE, previous_); }

 private:
  void (*previous_)(int);
};

class FfmpegPipe {
 public:
  FfmpegPipe(const std::string& args, std::string target) : target_(std::move(target)) {
    pipe_ = popen(("ffmpeg -y -loglevel error " + args).c_str(), "w");
    if (!pipe_) throw std::runtime_error("video: cannot start ffmpeg for " + target_);
  }
  ~FfmpegPipe() {
    if (pipe_) pclose(pipe_);
  }
  void write(const std::vector<unsigned char>& rgb) {
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size()) {
      close();  // throws with ffmpeg's status
      throw std::runtime_error("video: ffmpeg stopped reading while writing " + target_);
    }
  }
  void close() {
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
      throw std::runtime_error("video: ffmpeg failed to write " + target_ + " (exit status " +
                               std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : status) + ")");
  }

 private:
  std::string target_;
  FILE* pipe_ = nullptr;
};

}  // namespace

VideoReport renderWalkVideo(const RobotDescription& robot, const WalkSettings& settings, const std::string& path) {
  namespace fs = std::filesystem;
  if (!onPath("ffmpeg")) throw std::runtime_error("video: ffmpeg not found on PATH (install ffmpeg)");
  const fs::path video(path);
  const fs::path still = fs::path(video).replace_extension(".png");
  std::error_code ec;
  if (video.has_parent_path()) fs::create_directories(video.parent_path(), ec);
  if (ec) throw std::runtime_error("video: cannot create " + video.parent_path().string() + ": " + ec.message());

  const auto start = std::chrono::steady_clock::now();
  WalkSimulation walk(robot, settings);
  walk.settle();
  mjModel* m = walk.mujoco().mjModelPtr();
  mjData* d = walk.mujoco().mjDataPtr();
  OffscreenRenderer renderer(m, kWidth, kHeight);

  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_TRACKING;
  camera.trackbodyid = walk.mujoco().baseBody();
  camera.distance = 0.6;
  camera.elevation = -20.0;
  camera.azimuth = 120.0;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = d->subtree_com[3 * camera.trackbodyid + i];

  // A frame every control_rate / fps ticks (500 Hz / 30 fps: every 16.7th tick, accumulated so
  // the video keeps real time); the still is the frame nearest the middle of the walk.
  const double tick_dt = 1.0 / settings.control_rate, frame_dt = 1.0 / kFps;
  const double walk_end = walk.endTime();
  const double still_time = 0.5 * walk_end;
  bool still_written = false;
  int frames = 0;

  IgnoreSigpipe ignore_sigpipe;
  FfmpegPipe encoder(rawInput() + " -r " + std::to_string(kFps) + " -i - -vf vflip -pix_fmt yuv420p -c:v libx264 " +
                         shellQuote(video.string()),
                     video.string());
  double next_frame = 0.0;
  auto emit = [&] {
    const std::vector<unsigned char>& rgb = renderer.render(d, camera);
    encoder.write(rgb);
    ++frames;
    if (!still_written && walk.time() >= still_time) {
      FfmpegPipe png(rawInput() + " -i - -vf vflip -frames:v 1 " + shellQuote(still.string()), still.string());
      png.write(rgb);
      png.close();
      still_written = true;
    }
  };
  emit();  // t = 0: the settled stance
  next_frame = frame_dt;
  while (walk.tick()) {
    if (walk.time() + 0.5 * tick_dt >= next_frame) {
      emit();
      next_frame += frame_dt;
    }
  }
  if (!still_written) {  // the walk ended early (a fall): the last frame
    FfmpegPipe png(rawInput() + " -i - -vf vflip -frames:v 1 " + shellQuote(still.string()), still.string());
    png.write(renderer.render(d, camera));
    png.close();
  }
  encoder.close();

  VideoReport report;
  report.frames = frames;
  report.video_seconds = frames / static_cast<double>(kFps);
  report.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.still = still.string();
  report.backend = renderer.backend();
  return report;
}

}  // namespace legik::sim
