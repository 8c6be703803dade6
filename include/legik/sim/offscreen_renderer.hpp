// Headless rendering of a MuJoCo scene into an RGB buffer: an OpenGL context without a display
// (EGL on Mesa's surfaceless platform, else OSMesa), MuJoCo's own offscreen framebuffer, and
// mjr_readPixels. One renderer per process: MuJoCo binds its GL loader to the first platform.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace legik::sim {

class OffscreenRenderer {
 public:
  // Creates the GL context and MuJoCo's rendering context for `model` (which must outlive the
  // renderer). width × height must fit the model's offscreen buffer (<visual><global offwidth/
  // offheight>). Throws std::runtime_error when no GL context can be created.
  OffscreenRenderer(const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` seen from `camera` (a tracking camera's lookat moves towards its body);
  // returns width·height·3 bytes of RGB, rows bottom-up (OpenGL's order: flip vertically for
  // an image file).
  const std::vector<unsigned char>& render(mjData* data, mjvCamera& camera);

  int width() const { return width_; }
  int height() const { return height_; }
  // "EGL (surfaceless)" or "OSMesa", plus the GL renderer string.
  const std::string& backend() const { return backend_; }

 private:
  struct GlContext;
  const mjModel* model_;
  int width_, height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjvOption option_;
  mjrContext context_;
  std::vector<unsigned char> rgb_;
  std::string backend_;
};

}  // namespace legik::sim
