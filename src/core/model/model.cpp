#include "legik/model/model.hpp"

#include "legik/error.hpp"

namespace legik {

namespace {
std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }
}  // namespace

int Model::bodyIndex(std::string_view name) const {
  for (int b = 0; b < bodyCount(); ++b)
    if (bodies_[b].name == name) return b;
  throw ModelError("model " + quoted(name_) + ": no body named " + quoted(name) +
                   " (links merged by fixed joints are frames: use frameIndex)");
}

int Model::jointIndex(std::string_view joint_name) const {
  for (int b = 1; b < bodyCount(); ++b)
    if (bodies_[b].joint_name == joint_name) return jointOfBody(b);
  throw ModelError("model " + quoted(name_) + ": no movable joint named " + quoted(joint_name));
}

int Model::frameIndex(std::string_view name) const {
  for (int f = 0; f < frameCount(); ++f)
    if (frames_[f].name == name) return f;
  throw ModelError("model " + quoted(name_) + ": no link or frame named " + quoted(name));
}

bool Model::hasFrame(std::string_view name) const {
  for (const Frame& f : frames_)
    if (f.name == name) return true;
  return false;
}

}  // namespace legik
