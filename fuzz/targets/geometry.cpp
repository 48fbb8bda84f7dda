// Geometry (docs/geometry.md): a scenario whose `geometry:` places a robot,
// its base, obstacles, locations and objects, as `plan` and `validate` load
// it. The input is read as a scenario file in data/scenarios/geometry, the
// shipped geometry files' folder, so that its includes and robot
// descriptions resolve as theirs do (fuzz/seed.sh inlines them). The IK
// pre-images are left out (LoadOptions::compute_images): they are a search
// over the arm, seconds per scene, not reading.
#include <ltlmp/motion/errors.hpp>
#include <ltlmp/motion/world.hpp>

#include "common.hpp"

using namespace ltlmp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto source = fuzz::source_dir() / "data" / "scenarios" / "geometry" / "fuzz-input.yaml";
  motion::LoadOptions options;
  options.compute_images = false;
  options.package_paths.push_back(fuzz::source_dir() / "data" / "robots");
  try {
    const auto world = motion::load_world_string(fuzz::text(data, size), source, options);
    if (!world) fuzz::wrong("load_world_string returned no world and no error");
  } catch (const motion::GeometryError&) {
  }
  return 0;
}
