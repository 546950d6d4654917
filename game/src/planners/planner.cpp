// The registry of planner descriptors.
#include "game/planners/planner.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "engine/assert.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "game/scenario/scenario.h"

namespace game {

namespace {

std::deque<PlannerDescriptor>& Descriptors() {
  static std::deque<PlannerDescriptor> descriptors;  // initialised on first use
  return descriptors;
}

}  // namespace

bool RegisterPlanner(PlannerDescriptor descriptor) {
  for (const PlannerVariant& variant : descriptor.variants) {
    ENGINE_ASSERT(FindPlanner(variant.name) == nullptr);
  }
  ENGINE_ASSERT(descriptor.values.size() <= PlannerValues::kCapacity && descriptor.make);
  Descriptors().push_back(std::move(descriptor));
  return true;
}

std::vector<std::string> SettingsBlocksOf(const PlannerDescriptor& planner) {
  std::vector<std::string> blocks = planner.settingsBlocks;
  for (const SettingsBlock* block : SettingsBlocks()) {
    if (block->everyPlanner) blocks.push_back(block->path);
  }
  return blocks;
}

const PlannerDescriptor* FindPlanner(std::string_view name) {
  for (const PlannerDescriptor& descriptor : Descriptors()) {
    for (const PlannerVariant& variant : descriptor.variants) {
      if (variant.name == name) return &descriptor;
    }
  }
  return nullptr;
}

const PlannerDescriptor& PlannerOf(std::string_view name) {
  if (const PlannerDescriptor* descriptor = FindPlanner(name)) return *descriptor;
  std::string known;
  for (const auto& planner : PlannerNames()) known += (known.empty() ? "" : ", ") + planner;
  throw std::invalid_argument("unknown planner '" + std::string(name) +
                              "' (expected one of: " + known + ")");
}

const PlannerVariant& VariantOf(std::string_view name) {
  for (const PlannerVariant& variant : PlannerOf(name).variants) {
    if (variant.name == name) return variant;
  }
  ENGINE_ASSERT(false);
  std::abort();
}

std::vector<std::string> PlannerNames() {
  std::vector<std::string> names;
  for (const PlannerDescriptor& descriptor : Descriptors()) {
    for (const PlannerVariant& variant : descriptor.variants) names.push_back(variant.name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> PaperPlanners() {
  std::vector<std::pair<int, std::string>> ranked;
  for (const PlannerDescriptor& descriptor : Descriptors()) {
    for (const PlannerVariant& variant : descriptor.variants) {
      if (variant.paperTable) ranked.emplace_back(*variant.paperTable, variant.name);
    }
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> names;
  for (auto& [rank, name] : ranked) names.push_back(std::move(name));
  return names;
}

bool PlannerOptimises(std::string_view name) {
  const PlannerDescriptor* descriptor = FindPlanner(name);
  return descriptor != nullptr && descriptor->optimises;
}

bool PlannerDrives(std::string_view planner, RobotModel model) {
  const std::vector<RobotModel>& models = PlannerOf(planner).models;
  return std::find(models.begin(), models.end(), model) != models.end();
}

std::variant<PlannerEntry, std::string> ParsePlannerEntry(std::string_view text) {
  const auto colon = text.find(':');
  PlannerEntry entry{std::string(text.substr(0, colon)), std::nullopt};
  if (FindPlanner(entry.planner) == nullptr) {
    return "no planner " + entry.planner + " (" + engine::Joined(PlannerNames(), ", ") + ")";
  }
  if (colon == std::string_view::npos) return entry;
  const std::string_view model = text.substr(colon + 1);
  entry.model = ParseRobotModel(model);
  if (!entry.model) {
    return std::string(text) + ": no robot model " + std::string(model) + " (" +
           RobotModelList(RobotModels()) + ")";
  }
  return entry;
}

void CheckPlannerDrives(const Scenario& scenario, std::string_view planner, std::size_t from) {
  const std::string given(planner);
  for (std::size_t k = from; k <= scenario.otherRobots.size(); ++k) {
    const std::string& name = PlannerOfRobot(scenario, k, given);
    const RobotModel model =
        k == 0 ? scenario.robot.model : scenario.otherRobots[k - 1].robot.model;
    if (PlannerDrives(name, model)) continue;
    std::vector<std::string> drivers;
    for (const std::string& other : PlannerNames()) {
      if (PlannerDrives(other, model)) drivers.push_back(other);
    }
    const std::string robot =
        scenario.otherRobots.empty() ? "robot.model" : "robot " + std::to_string(k + 1);
    std::string problem = robot + ": planner " + name + " does not drive a " +
                          std::string(RobotModelName(model)) + " robot (it drives " +
                          RobotModelList(PlannerOf(name).models) + ")";
    if (!drivers.empty()) problem += "; " + engine::Joined(drivers, ", ") + " do";
    throw engine::InputError(scenario.path, 0, 0, problem);
  }
}

std::unique_ptr<Brain> MakeBrain(std::string_view name, const PlannerSettings& settings,
                                 std::uint64_t seed) {
  const PlannerDescriptor& descriptor = PlannerOf(name);
  const std::string variant(name);
  return descriptor.make({variant, settings, seed});
}

std::uint64_t DefaultSeed(std::string_view name, const PlannerSettings& settings) {
  const PlannerDescriptor& descriptor = PlannerOf(name);
  return descriptor.seedSetting.empty() ? 1 : settings.Seed(descriptor.seedSetting);
}

}  // namespace game
