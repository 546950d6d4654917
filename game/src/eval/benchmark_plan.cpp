// The benchmark's plan: what identifies a benchmark (its fingerprint, so that shards and resumed
// runs are checked against it), its scenes, and reading it back from summary.json.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/decimal.h"
#include "engine/file_input.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "game/core/request_error.h"
#include "game/eval/benchmark.h"
#include "game/planners/planner.h"
#include "game/world/simulation.h"

namespace game {

namespace fs = std::filesystem;

void Fingerprint::Add(std::string_view text) {
  // FNV-1a over the bytes, then a separator no text holds, so ("ab", "c") != ("a", "bc").
  for (const char c : text) {
    m_hash ^= static_cast<unsigned char>(c);
    m_hash *= 0x100000001b3ULL;
  }
  m_hash ^= 0xff;
  m_hash *= 0x100000001b3ULL;
}

std::string Fingerprint::Hex() const {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(m_hash));
  return text;
}

std::vector<Episode> BenchmarkPlan::EpisodeList() const {
  return game::EpisodeList(scenes.size(), planners.size(), seedBase, seeds);
}

std::string BenchmarkPlan::ShardName() const {
  if (!shard) return "the whole benchmark";
  return "shard " + std::to_string(shard->k) + "/" + std::to_string(shard->n);
}

using engine::Joined;

std::string PlanFingerprint(const Suite& suite, const BenchmarkPlan& plan) {
  Fingerprint fingerprint;
  for (const SuiteScene& scene : suite.scenes) {
    fingerprint.Add(scene.id);
    fingerprint.Add(scene.text);
  }
  fingerprint.Add(Joined(plan.planners));
  fingerprint.Add(std::to_string(plan.seeds) + "/" + std::to_string(plan.seedBase));
  for (const std::string& setting : plan.settings) fingerprint.Add(setting);
  fingerprint.Add(plan.unlimitedWork ? "unlimited" : "budget");
  fingerprint.Add(engine::SeventeenDigits(plan.discomfortDistance));
  return fingerprint.Hex();
}

std::vector<Scenario> ParseScenes(const Suite& suite, const BenchmarkPlan& plan) {
  LoadOptions load;
  load.unlimitedWork = plan.unlimitedWork;
  std::vector<Scenario> scenes;
  scenes.reserve(suite.scenes.size());
  for (const SuiteScene& scene : suite.scenes) {
    Scenario parsed = ParseScenario(scene.text, scene.path, load);
    ApplyAssignments(plan.settings, parsed.planner);
    CheckSettings(parsed);
    // A planner that does not drive a scene's robot is refused before any episode runs.
    for (const std::string& name : plan.planners) {
      const auto entry = std::get<PlannerEntry>(ParsePlannerEntry(name));
      CheckPlannerDrives(entry.model ? WithRobotModel(parsed, *entry.model) : parsed,
                         entry.planner);
    }
    scenes.push_back(std::move(parsed));
  }
  return scenes;
}

StoredPlan ReadSummary(const fs::path& file) {
  const std::string name = file.string();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(engine::ReadFileBounded(file, 256u << 20, "summary file"));
  } catch (const nlohmann::json::exception& error) {
    throw engine::InputError(name, 0, 0, std::string("not a benchmark summary: ") + error.what());
  }
  StoredPlan stored;
  BenchmarkPlan& plan = stored.plan;
  try {
    plan.version = json.at("dbugsim").get<std::string>();
    const auto& suite = json.at("suite");
    plan.suite = suite.at("given").get<std::string>();
    plan.suitePath = suite.at("path").get<std::string>();
    plan.suiteName = suite.at("name").get<std::string>();
    plan.fingerprint = suite.at("fingerprint").get<std::string>();
    plan.planners = json.at("planners").get<std::vector<std::string>>();
    plan.seeds = json.at("seeds").get<std::uint64_t>();
    plan.seedBase = json.at("seed_base").get<std::uint64_t>();
    plan.settings = json.at("settings").get<std::vector<std::string>>();
    plan.unlimitedWork = json.at("no_work_budget").get<bool>();
    plan.discomfortDistance = json.at("discomfort_distance_m").get<double>();
    if (!json.at("shard").is_null()) {
      plan.shard = ParseShard(json.at("shard").get<std::string>());
      if (!plan.shard) {
        throw engine::InputError(
            name, 0, 0, "'shard' must be K/N with 1 <= K <= N <= " + std::to_string(kMaxShards));
      }
    }
    plan.scenes = json.at("scenes").get<std::vector<std::string>>();
    stored.complete = json.at("complete").get<bool>();
    stored.done = json.at("episodes_done").get<std::size_t>();
    if (json.contains("episodes_fingerprint")) {
      stored.episodesFingerprint = json.at("episodes_fingerprint").get<std::string>();
    }
  } catch (const nlohmann::json::exception& error) {
    throw engine::InputError(name, 0, 0, std::string("not a benchmark summary: ") + error.what());
  }
  if (plan.planners.empty() || plan.seeds == 0 || plan.scenes.empty()) {
    throw engine::InputError(name, 0, 0, "the summary names no planners, seeds or scenes");
  }
  return stored;
}

std::optional<std::string> PlanDifference(const BenchmarkPlan& a, const std::string& aName,
                                          const BenchmarkPlan& b, const std::string& bName) {
  const auto differs = [&](const std::string& what, const std::string& x, const std::string& y) {
    return aName + " has " + what + " " + x + ", " + bName + " has " + y;
  };
  if (a.version != b.version) return differs("dbugsim version", a.version, b.version);
  if (a.planners != b.planners) {
    return differs("planners", Joined(a.planners), Joined(b.planners));
  }
  if (a.seeds != b.seeds || a.seedBase != b.seedBase) {
    return differs("seeds", std::to_string(a.seeds) + " from " + std::to_string(a.seedBase),
                   std::to_string(b.seeds) + " from " + std::to_string(b.seedBase));
  }
  if (a.settings != b.settings || a.unlimitedWork != b.unlimitedWork ||
      a.discomfortDistance != b.discomfortDistance) {
    // Appended, not "[" + ...: GCC 12 warns falsely of overlap (-Wrestrict) on that.
    const auto bracketed = [](const std::vector<std::string>& settings) {
      std::string text = "[";
      text += Joined(settings, " ");
      text += "]";
      return text;
    };
    return differs("settings", bracketed(a.settings), bracketed(b.settings));
  }
  if (a.scenes != b.scenes || a.fingerprint != b.fingerprint) {
    return differs("suite", a.suite + " (" + a.fingerprint + ")",
                   b.suite + " (" + b.fingerprint + ")");
  }
  return std::nullopt;
}

std::string EpisodesFingerprint(const std::string& csv) {
  Fingerprint fingerprint;
  fingerprint.Add(csv);
  return fingerprint.Hex();
}

std::string EpisodesCsv(const std::vector<EpisodeRecord>& episodes) {
  std::string csv = EpisodeCsvHeader();
  for (const auto& e : episodes) csv += EpisodeCsvRow(e);
  return csv;
}

}  // namespace game
