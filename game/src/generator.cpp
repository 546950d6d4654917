// The registry of scene generators and what they share.
#include "game/generator.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "engine/decimal.h"

namespace game {

namespace {

std::vector<std::unique_ptr<GeneratorDescriptor>>& Registry() {
  static std::vector<std::unique_ptr<GeneratorDescriptor>> registry;
  return registry;
}

}  // namespace

bool RegisterGenerator(GeneratorDescriptor descriptor) {
  for (const auto& known : Registry()) {
    if (known->name == descriptor.name) {
      throw std::logic_error("generator '" + descriptor.name + "' registered twice");
    }
  }
  Registry().push_back(std::make_unique<GeneratorDescriptor>(std::move(descriptor)));
  return true;
}

std::vector<std::string> GeneratorNames() {
  std::vector<std::string> names;
  for (const auto& descriptor : Registry()) names.push_back(descriptor->name);
  std::sort(names.begin(), names.end());
  return names;
}

const GeneratorDescriptor& GeneratorOf(std::string_view name) {
  for (const auto& descriptor : Registry()) {
    if (descriptor->name == name) return *descriptor;
  }
  throw std::invalid_argument("unknown generator '" + std::string(name) + "'");
}

std::uint64_t SceneSeed(std::uint64_t seed, int index) {
  // SplitMix64 (Steele, Lea and Flood 2014) of the seed stepped index + 1 times.
  std::uint64_t z = seed + (static_cast<std::uint64_t>(index) + 1) * 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::string LimitedRobotScene(const std::string& name, double duration, engine::Vec2 start,
                              engine::Vec2 goal) {
  using engine::ShortestDecimal;
  return "name: " + name + "\ndt: 0.03\nduration: " + ShortestDecimal(duration) +
         "\nrobot:\n  start: {x: " + ShortestDecimal(start.x) + ", y: " + ShortestDecimal(start.y) +
         ", theta: 0.0}\n  limits: {v_max: 0.8, omega_max: 3.0, accel_max: 1.5, alpha_max: 10.0}\n"
         "goal: {x: " +
         ShortestDecimal(goal.x) + ", y: " + ShortestDecimal(goal.y) +
         ", tolerance: 0.05}\nobstacles:\n";
}

}  // namespace game
