// A walk rendered offscreen (`legik walk --video`, legik.walk(video=...)): 30 fps, 1280×720, a
// camera tracking the base, piped as raw RGB into ffmpeg (H.264 MP4), plus a still PNG of a
// frame mid-walk beside it.
#pragma once

#include <string>

#include "legik/sim/walk_settings.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::sim {

struct VideoReport {
  int frames = 0;
  double video_seconds = 0.0;  // s of video (frames / 30)
  double wall_time = 0.0;      // s it took (the walk and the rendering)
  std::string still;           // the PNG's path
  std::string backend;         // the OpenGL backend that rendered it (OffscreenRenderer::backend)
};

// Walks `settings` (a WalkSimulation of its own) and writes the MP4 at `path`, the PNG beside it
// (.png). Throws std::runtime_error naming the cause: no ffmpeg on PATH, a folder it cannot
// create, ffmpeg failing, no OpenGL context.
VideoReport renderWalkVideo(const RobotDescription& robot, const WalkSettings& settings, const std::string& path);

}  // namespace legik::sim
