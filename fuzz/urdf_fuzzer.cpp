// libFuzzer target: URDF text → legik::urdf::builderFromString → ModelBuilder::build. Bad input
// must give a one-line ModelError naming the source; a model that loads must have finite
// kinematics within its limits (finite_kinematics.hpp). Anything else aborts.
#include <cstddef>
#include <cstdint>
#include <string>

#include "finite_kinematics.hpp"
#include "legik/error.hpp"
#include "legik/urdf/urdf_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.urdf";
  try {
    const legik::Model model = legik::urdf::builderFromString(xml, source).build();
    legik::fuzz::requireFiniteKinematics(model, legik::fuzz::hashOf(data, size));
  } catch (const legik::ModelError& e) {
    legik::fuzz::requireOneLineError(e.what(), source);
  }
  return 0;
}
