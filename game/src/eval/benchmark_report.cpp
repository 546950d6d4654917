// What the benchmark writes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string_view>
#include <tuple>

#include "benchmark_files.h"
#include "engine/assert.h"
#include "engine/chart.h"
#include "engine/decimal.h"
#include "engine/file_input.h"
#include "engine/file_output.h"
#include "engine/input_error.h"
#include "engine/printable.h"
#include "engine/workers.h"
#include "game/eval/confidence_intervals.h"
#include "game/render/scene_figures.h"

namespace game {

namespace fs = std::filesystem;

namespace {

// digits < 0 asks for that many significant digits (clearances span micrometres to metres).
std::string Fixed(double value, int digits) {
  return digits < 0 ? engine::SignificantDigits(value, -digits)
                    : engine::FixedDigits(value, digits);
}

}  // namespace

namespace {

// A metric summed up over some episodes: its mean with a bootstrap interval, or its maximum.
struct Mean {
  std::size_t count = 0;
  double mean = 0.0;  // or the maximum (Summary::Max)
  Interval interval;
};

// The metrics the report sums up, in MetricColumns' order.
const std::vector<const MetricColumn*>& Summarised() {
  static const std::vector<const MetricColumn*> columns = [] {
    std::vector<const MetricColumn*> summarised;
    for (const MetricColumn& column : MetricColumns()) {
      if (column.summary != Summary::None) summarised.push_back(&column);
    }
    return summarised;
  }();
  return columns;
}

struct PlannerResults {
  std::string planner;
  std::size_t episodes = 0;
  std::array<std::size_t, kOutcomeCount> outcomes{};
  std::array<Interval, kOutcomeCount> wilson{};
  std::vector<Mean> means;  // Summarised() order
};

// The outcomes a report shows: success, collision and timeout always, no path where an episode
// had it (so that reports of benchmarks without a global planner read as they always did).
std::size_t ShownOutcomes(const std::vector<PlannerResults>& results) {
  for (const PlannerResults& r : results) {
    if (r.outcomes[static_cast<std::size_t>(Outcome::NoPath)] > 0) return kOutcomeCount;
  }
  return 3;
}

std::vector<double> Values(const std::vector<const EpisodeRecord*>& episodes, Metric metric,
                           bool successesOnly) {
  std::vector<double> values;
  for (const auto* e : episodes) {
    if (successesOnly && e->outcome != Outcome::Success) continue;
    if (const auto value = (*e)[metric]) values.push_back(*value);
  }
  return values;
}

// A pooled metric's values and weights: one pair per episode that defines the weight (a value
// it does not define weighs nothing).
std::pair<std::vector<double>, std::vector<double>> Weighted(
    const std::vector<const EpisodeRecord*>& episodes, const MetricColumn& column) {
  const auto& columns = MetricColumns();
  const auto weight = std::find_if(columns.begin(), columns.end(), [&](const MetricColumn& c) {
    return std::string_view(c.key) == column.weight;
  });
  ENGINE_ASSERT(weight != columns.end());
  std::vector<double> values, weights;
  for (const auto* e : episodes) {
    const auto w = (*e)[weight->metric];
    if (!w) continue;
    const auto value = (*e)[column.metric];
    values.push_back(value.value_or(0.0));
    weights.push_back(value ? *w : 0.0);
  }
  return {std::move(values), std::move(weights)};
}

std::vector<const EpisodeRecord*> EpisodesOf(const std::vector<EpisodeRecord>& all,
                                             const std::string& planner) {
  std::vector<const EpisodeRecord*> selected;
  for (const auto& e : all) {
    if (e.planner == planner) selected.push_back(&e);
  }
  return selected;
}

std::vector<PlannerResults> Results(const BenchmarkPlan& plan,
                                    const std::vector<EpisodeRecord>& episodes, int jobs) {
  std::vector<PlannerResults> results;
  const auto& summarised = Summarised();
  std::vector<std::vector<double>> samples;  // per planner, then metric; none for a maximum
  std::vector<std::vector<double>> weights;  // the same, for a pooled metric
  for (std::size_t p = 0; p < plan.planners.size(); ++p) {
    PlannerResults r;
    r.planner = plan.planners[p];
    const auto selected = EpisodesOf(episodes, r.planner);
    r.episodes = selected.size();
    for (const auto* e : selected) ++r.outcomes[static_cast<std::size_t>(e->outcome)];
    for (std::size_t o = 0; o < kOutcomeCount; ++o) {
      r.wilson[o] = WilsonInterval(r.outcomes[o], r.episodes);
    }
    for (const MetricColumn* column : summarised) {
      std::vector<double> values =
          Values(selected, column->metric, column->summary == Summary::MeanOfSuccesses);
      Mean mean;
      mean.count = values.size();
      std::vector<double> weighing;
      if (column->summary == Summary::Pooled) {
        std::tie(values, weighing) = Weighted(selected, *column);
        double sum = 0.0, total = 0.0;
        for (std::size_t i = 0; i < values.size(); ++i) {
          sum += weighing[i] * values[i];
          total += weighing[i];
        }
        mean.count = total > 0.0 ? values.size() : 0;
        mean.mean = total > 0.0 ? sum / total : 0.0;
        if (total == 0.0) values.clear();
      } else if (column->summary == Summary::Max) {
        if (!values.empty()) mean.mean = *std::max_element(values.begin(), values.end());
        values.clear();
      } else {
        double sum = 0.0;
        for (const double v : values) sum += v;
        if (mean.count > 0) mean.mean = sum / static_cast<double>(mean.count);
      }
      samples.push_back(std::move(values));
      weights.push_back(std::move(weighing));
      r.means.push_back(mean);
    }
    results.push_back(std::move(r));
  }
  // The bootstraps are most of a report's time: on the workers, each seeded by its planner's
  // and metric's places, so that a report made again (on any number of workers) is the same.
  engine::ForEachIndex(samples.size(), jobs, [&](std::size_t i) {
    const std::size_t p = i / summarised.size(), m = i % summarised.size();
    if (samples[i].empty()) return;
    const std::uint64_t seed = 1000 * (p + 1) + m;
    results[p].means[m].interval = weights[i].empty()
                                       ? BootstrapMeanInterval(samples[i], seed)
                                       : BootstrapPooledInterval(samples[i], weights[i], seed);
  });
  return results;
}

nlohmann::ordered_json IntervalJson(const Interval& interval) {
  return nlohmann::ordered_json::array({interval.lower, interval.upper});
}

nlohmann::ordered_json PlanJson(const BenchmarkPlan& plan) {
  nlohmann::ordered_json json;
  json["dbugsim"] = plan.version;
  json["suite"] = {{"given", plan.suite},
                   {"path", plan.suitePath},
                   {"name", plan.suiteName},
                   {"fingerprint", plan.fingerprint}};
  json["planners"] = plan.planners;
  json["seeds"] = plan.seeds;
  json["seed_base"] = plan.seedBase;
  json["settings"] = plan.settings;
  json["no_work_budget"] = plan.unlimitedWork;
  json["discomfort_distance_m"] = plan.discomfortDistance;
  json["shard"] = plan.shard ? nlohmann::ordered_json(std::to_string(plan.shard->k) + "/" +
                                                      std::to_string(plan.shard->n))
                             : nlohmann::ordered_json(nullptr);
  json["episodes"] = plan.Episodes();
  return json;
}

bool Reports(const BenchmarkPlan& plan, bool complete) {
  return complete && (!plan.shard || plan.shard->n == 1);
}

nlohmann::ordered_json SummaryWith(const BenchmarkPlan& plan,
                                   const std::vector<EpisodeRecord>& episodes, bool complete,
                                   const std::vector<PlannerResults>& results) {
  nlohmann::ordered_json json = PlanJson(plan);
  json["episodes_done"] = episodes.size();
  json["complete"] = complete;
  if (complete) json["episodes_fingerprint"] = EpisodesFingerprint(EpisodesCsv(episodes));
  if (Reports(plan, complete)) {
    nlohmann::ordered_json planners = nlohmann::ordered_json::object();
    for (const PlannerResults& r : results) {
      nlohmann::ordered_json entry;
      entry["episodes"] = r.episodes;
      for (std::size_t o = 0; o < ShownOutcomes(results); ++o) {
        entry[OutcomeNames()[o]] = {
            {"count", r.outcomes[o]},
            {"rate", r.episodes ? static_cast<double>(r.outcomes[o]) / r.episodes : 0.0},
            {"wilson95", IntervalJson(r.wilson[o])}};
      }
      const auto& summarised = Summarised();
      for (std::size_t m = 0; m < summarised.size(); ++m) {
        const MetricColumn& column = *summarised[m];
        const Mean& mean = r.means[m];
        if (column.summary == Summary::Max) {
          entry[column.key] = mean.count ? nlohmann::ordered_json(mean.mean) : nullptr;
          continue;
        }
        const bool pooled = column.summary == Summary::Pooled;
        entry[column.key] = {{"over", column.summary == Summary::MeanOfSuccesses ? "successes"
                                      : pooled ? std::string("episodes pooled by ") + column.weight
                                               : "episodes"},
                             {"count", mean.count},
                             {"mean", mean.count ? nlohmann::ordered_json(mean.mean)
                                                 : nlohmann::ordered_json(nullptr)},
                             {"bootstrap95", mean.count ? IntervalJson(mean.interval)
                                                        : nlohmann::ordered_json(nullptr)}};
      }
      planners[r.planner] = std::move(entry);
    }
    json["results"] = std::move(planners);
    nlohmann::ordered_json paired = nlohmann::ordered_json::array();
    for (std::size_t p = 1; p < plan.planners.size(); ++p) {
      const auto c = ComparePlanners(episodes, plan.planners[0], plan.planners[p]);
      paired.push_back({{"a", plan.planners[0]},
                        {"b", plan.planners[p]},
                        {"a_wins", c.wins},
                        {"b_wins", c.losses},
                        {"ties", c.ties},
                        {"sign_test_p", c.pValue}});
    }
    json["paired"] = std::move(paired);
  }
  json["scenes"] = plan.scenes;
  return json;
}

}  // namespace

nlohmann::ordered_json SummaryJson(const BenchmarkPlan& plan,
                                   const std::vector<EpisodeRecord>& episodes, bool complete) {
  return SummaryWith(
      plan, episodes, complete,
      Reports(plan, complete) ? Results(plan, episodes, 1) : std::vector<PlannerResults>{});
}

namespace {

std::string MeanCell(const MetricColumn& column, const Mean& mean) {
  if (mean.count == 0) return "-";
  const std::string value = Fixed(column.scale * mean.mean, column.digits);
  if (column.summary == Summary::Max) return value;
  return value + " [" + Fixed(column.scale * mean.interval.lower, column.digits) + ", " +
         Fixed(column.scale * mean.interval.upper, column.digits) + "]";
}

// The worst episode of a planner run again for its picture: the robot's whole path and the
// state at its end.
struct Replayed {
  std::vector<engine::Vec2> path;
  std::vector<std::vector<engine::Vec2>> otherPaths;
  SceneState state;
};

Replayed Replay(const Scenario& scenario, const EpisodeRecord& worst, double discomfortDistance) {
  Replayed run;
  run.otherPaths.resize(scenario.otherRobots.size());
  EpisodeOptions options;
  options.discomfortDistance = discomfortDistance;
  RunEpisode(scenario, worst.planner, worst.seed, options,
             [&](Simulation& simulation, engine::Entity robot) {
               const auto& s = simulation.Robot(robot);
               run.path.push_back(s.pose.Position());
               run.state.time = simulation.Time();
               run.state.robot = s.pose;
               run.state.obstacles = simulation.ObstaclePoses();
               run.state.present = simulation.ObstaclesPresent();
               run.state.others.clear();
               for (std::size_t k = 1; k < simulation.Robots().size(); ++k) {
                 run.state.others.push_back(simulation.Robot(simulation.Robots()[k]).pose);
                 run.otherPaths[k - 1].push_back(run.state.others.back().Position());
               }
             });
  return run;
}

engine::Image WorstPicture(const Scenario& scenario, const EpisodeRecord& worst, Replayed& run) {
  run.state.path = run.path;
  for (const auto& other : run.otherPaths) run.state.otherPaths.push_back(other);
  WorldBox box = SceneBox(scenario);
  for (const engine::Vec2 p : run.path) {
    box.minX = std::min(box.minX, p.x - 0.5);
    box.maxX = std::max(box.maxX, p.x + 0.5);
    box.minY = std::min(box.minY, p.y - 0.5);
    box.maxY = std::max(box.maxY, p.y + 0.5);
  }
  PanelLayout layout = LayoutFor(box);
  // A thumbnail: the longer side of the plot at most 360 pixels.
  layout.pixelsPerMetre =
      std::min(layout.pixelsPerMetre, 360.0 / std::max(box.maxX - box.minX, box.maxY - box.minY));
  const engine::Vec2 size = PanelSize(layout);
  engine::Canvas canvas(static_cast<int>(std::ceil(size.x)), static_cast<int>(std::ceil(size.y)));
  canvas.Clear(palette::kBackground);
  DrawPanel(canvas, {0, 0}, scenario, run.state,
            worst.planner + ", seed " + std::to_string(worst.seed) + ": " +
                OutcomeNames()[static_cast<std::size_t>(worst.outcome)] +
                " (t = " + Fixed(run.state.time, 2) + " s)",
            layout);
  return canvas.Snapshot();
}

// A file name part for a planner or scene id: letters, digits, '-', '_' and '.' kept.
std::string FileNamePart(const std::string& text) {
  std::string part;
  for (const char c : text) {
    const bool plain =
        std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+';
    part += plain ? c : '_';
  }
  return part;
}

void AddPng(engine::OutputBatch& batch, const fs::path& path, const engine::Image& image) {
  const auto bytes = engine::EncodePng(image);
  if (!bytes) throw engine::OutputError(path.string() + ": cannot encode PNG");
  batch.Add(path, *bytes);
}

}  // namespace

BenchmarkTexts WriteBenchmark(const fs::path& out, const BenchmarkPlan& plan, const Suite& suite,
                              const std::vector<Scenario>& scenes,
                              const std::vector<EpisodeRecord>& episodes, int jobs) {
  std::vector<EpisodeRecord> sorted = episodes;
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.episode < b.episode; });
  const std::vector<PlannerResults> results = Results(plan, sorted, jobs);
  std::ostringstream md;
  md << "# Benchmark: " << plan.suiteName << "\n\n"
     << "dbugsim " << plan.version << ", suite `" << plan.suite << "` (fingerprint "
     << plan.fingerprint << "): " << plan.scenes.size() << " scenes x " << plan.planners.size()
     << " planners x " << plan.seeds << " seeds (from " << plan.seedBase
     << ") = " << plan.Episodes() << " episodes.";
  if (!plan.settings.empty()) md << " Settings: `" << engine::Joined(plan.settings, " ") << "`.";
  md << " Discomfort distance " << plan.discomfortDistance << " m.\n\n";

  md << "## Outcomes (95 % Wilson intervals)\n\n"
     << "| Planner | Episodes | Success (%) | Collision (%) | Timeout (%) |"
     << (ShownOutcomes(results) > 3 ? " No path (%) |" : "") << "\n"
     << "|---|---|---|---|---|" << (ShownOutcomes(results) > 3 ? "---|" : "") << "\n";
  for (const PlannerResults& r : results) {
    md << "| " << r.planner << " | " << r.episodes;
    for (std::size_t o = 0; o < ShownOutcomes(results); ++o) {
      const double rate =
          r.episodes ? 100.0 * r.outcomes[o] / static_cast<double>(r.episodes) : 0.0;
      md << " | " << Fixed(rate, 1) << " [" << Fixed(100.0 * r.wilson[o].lower, 1) << ", "
         << Fixed(100.0 * r.wilson[o].upper, 1) << "]";
    }
    md << " |\n";
  }
  md << "\n![Success rates](figures/success_rate.png)\n\n";

  const auto& summarised = Summarised();
  // One of the report's tables of sums: its metrics' columns, then one a row adds, if any.
  const auto sumsTable = [&](ReportTable table, const char* extraHeading,
                             const std::function<std::string(const PlannerResults&)>& extra) {
    md << "| Planner |";
    std::string rule = "|---|";
    for (const MetricColumn* column : summarised) {
      if (column->table != table) continue;
      md << " " << column->heading << " |";
      rule += "---|";
    }
    if (extraHeading) {
      md << " " << extraHeading << " |";
      rule += "---|";
    }
    md << "\n" << rule << "\n";
    for (const PlannerResults& r : results) {
      md << "| " << r.planner << " |";
      for (std::size_t m = 0; m < summarised.size(); ++m) {
        if (summarised[m]->table == table)
          md << " " << MeanCell(*summarised[m], r.means[m]) << " |";
      }
      if (extra) md << extra(r);
      md << "\n";
    }
    md << "\n";
  };
  md << "## Metrics (means, 95 % bootstrap intervals)\n\n";
  sumsTable(ReportTable::Progress, nullptr, {});
  sumsTable(ReportTable::Safety, nullptr, {});
  md << "¹ Of successful episodes. SPL: success x straight line / max(path, straight line) "
        "(Anderson et al. 2018). Discomfort: share of ticks with an agent nearer than "
     << plan.discomfortDistance << " m (CrowdNav).\n\n";
  const bool crowds = std::any_of(results.begin(), results.end(), [&](const PlannerResults& r) {
    for (std::size_t m = 0; m < summarised.size(); ++m) {
      if (summarised[m]->table == ReportTable::CrowdNav && r.means[m].count > 0) return true;
    }
    return false;
  });
  if (crowds) {
    md << "CrowdNav's own measures (its test's explorer.py; docs/benchmark.md, CrowdNav's "
          "metrics): the discounted return, and pooled over the episodes the share of steps "
          "in danger and the mean least separation on them:\n\n";
    sumsTable(ReportTable::CrowdNav, nullptr, {});
  }
  md << "Social measures (Francis et al. 2023; docs/benchmark.md, Social metrics): among the "
        "agents there, surface to surface, personal space "
     << kPersonalSpace
     << " m; the least time to collision at the velocities then, over the episodes where one "
        "was on course to touch; path irregularity, the turning beyond what reaching the goal "
        "needs per metre; stalled, time below "
     << kStallSpeed << " m/s short of the goal:\n\n";
  sumsTable(ReportTable::Social, nullptr, {});
  md << ""
     << "![Time to goal](figures/time_to_goal.png) ![Path length](figures/path_length.png)\n\n";

  md << "## Planner CPU time per tick and wall clock per global plan (means over episodes, 95 % "
        "bootstrap intervals)\n\n";
  const auto execTime = std::find_if(summarised.begin(), summarised.end(), [](const auto* column) {
    return column->metric == Metric::ExecTime;
  });
  sumsTable(ReportTable::Cost, "Episodes per second (one core)", [&](const PlannerResults& r) {
    const Mean& exec = r.means[static_cast<std::size_t>(execTime - summarised.begin())];
    return " " + (exec.count && exec.mean > 0 ? Fixed(1.0 / exec.mean, 1) : std::string("-")) +
           " |";
  });
  md << "These depend on the machine; every other number above does not.\n\n"
     << "![Planner CPU time per tick](figures/planner_cpu.png)\n\n";

  if (plan.planners.size() > 1) {
    md << "## Paired comparisons with " << plan.planners[0]
       << " (same scene and seed; a success beats a failure, the sooner of two successes wins)\n\n"
       << "| Planner | " << plan.planners[0] << " wins | Planner wins | Ties | Sign test p |\n"
       << "|---|---|---|---|---|\n";
    for (std::size_t p = 1; p < plan.planners.size(); ++p) {
      const auto c = ComparePlanners(sorted, plan.planners[0], plan.planners[p]);
      md << "| " << plan.planners[p] << " | " << c.wins << " | " << c.losses << " | " << c.ties
         << " | " << engine::SignificantDigits(c.pValue, 3) << " |\n";
    }
    md << "\n";
  }

  std::error_code error;
  engine::CreateFolder(out / "figures");
  engine::OutputBatch batch;
  md << "## Worst episodes\n\nA collision before a timeout before a success; among collisions the "
        "most ticks in contact.\n\n";
  // The worst episodes run again on the workers (drawing stays on this thread: the font is
  // shared).
  std::vector<std::size_t> worst, worstScene;
  for (const std::string& planner : plan.planners) {
    if (const auto w = WorstEpisode(sorted, planner)) {
      worst.push_back(*w);
      const auto at = std::find(plan.scenes.begin(), plan.scenes.end(), sorted[*w].scene);
      worstScene.push_back(static_cast<std::size_t>(at - plan.scenes.begin()));
    }
  }
  std::vector<Replayed> replays(worst.size());
  engine::ForEachIndex(worst.size(), jobs, [&](std::size_t i) {
    replays[i] = Replay(scenes[worstScene[i]], sorted[worst[i]], plan.discomfortDistance);
  });
  std::string settings;
  for (const std::string& setting : plan.settings) settings += " --set " + setting;
  for (std::size_t i = 0; i < worst.size(); ++i) {
    const EpisodeRecord& e = sorted[worst[i]];
    const std::size_t scene = worstScene[i];
    const std::string picture = "figures/worst_" + FileNamePart(e.planner) + ".png";
    AddPng(batch, out / picture, WorstPicture(scenes[scene], e, replays[i]));
    // A generated scene has no file of its own: the report keeps a copy to open. The link is
    // relative to the report, the commands to where the benchmark was run.
    std::string link, file;
    if (suite.scenes[scene].file.empty()) {
      engine::CreateFolder(out / "scenes");
      link = "scenes/" + FileNamePart(e.scene) + ".yaml";
      file = (out / link).string();
      batch.Add(out / link, suite.scenes[scene].text);
    } else {
      file = suite.scenes[scene].file;
      link = fs::relative(fs::absolute(file), fs::absolute(out), error).generic_string();
      if (error || link.empty()) link = fs::absolute(file).string();
    }
    md << "### " << e.planner << ": " << OutcomeNames()[static_cast<std::size_t>(e.outcome)]
       << " on " << e.scene << ", seed " << e.seed << "\n\n![" << e.planner << "](" << picture
       << ")\n\nScene [" << link << "](" << link << "): open it with `dbugsim edit " << file
       << "`, run it again with `dbugsim run " << file << " --planner " << e.planner << " --seed "
       << e.seed << settings << "`.\n\n";
  }

  std::vector<engine::Bar> bars;
  std::vector<engine::BoxGroup> times, lengths, cpu;
  for (const PlannerResults& r : results) {
    const double rate = r.episodes ? 100.0 * r.outcomes[0] / static_cast<double>(r.episodes) : 0.0;
    bars.push_back({r.planner, rate, 100.0 * r.wilson[0].lower, 100.0 * r.wilson[0].upper});
    const auto selected = EpisodesOf(sorted, r.planner);
    times.push_back({r.planner, Values(selected, Metric::TimeToGoal, true)});
    lengths.push_back({r.planner, Values(selected, Metric::PathLength, true)});
    std::vector<double> micro = Values(selected, Metric::PlannerCpuMean, false);
    for (double& v : micro) v *= 1e6;
    cpu.push_back({r.planner, micro});
  }
  AddPng(batch, out / "figures/success_rate.png",
         engine::BarChart("Success rate, 95 % Wilson intervals", "%", bars, 100.0));
  AddPng(batch, out / "figures/time_to_goal.png",
         engine::BoxPlot("Time to goal, successful episodes", "s", times));
  AddPng(batch, out / "figures/path_length.png",
         engine::BoxPlot("Path length, successful episodes", "m", lengths));
  AddPng(batch, out / "figures/planner_cpu.png",
         engine::BoxPlot("Planner CPU per tick, episode means", "µs", cpu, true));
  batch.Add(out / "episodes.csv", EpisodesCsv(sorted));
  BenchmarkTexts texts{md.str(), SummaryWith(plan, sorted, true, results).dump(2) + "\n"};
  batch.Add(out / "summary.json", texts.summary);
  batch.Add(out / "report.md", texts.report);
  batch.Commit();
  return texts;
}

}  // namespace game
