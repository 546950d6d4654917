// `dbugsim settings`: the settings tables as Markdown.
#include "settings_command.h"

#include <iostream>
#include <string>
#include <vector>

#include "game/agents/agents.h"
#include "game/agents/respawn.h"
#include "game/core/settings.h"
#include "game/generators/generator.h"
#include "game/planners/planner.h"
#include "game/scenario/limits.h"

namespace cli {

namespace {

// A table cell: pipes would end the cell.
std::string Cell(const std::string& text) {
  std::string cell;
  for (char c : text) {
    if (c == '|') cell.push_back('\\');
    cell.push_back(c);
  }
  return cell;
}

void Table(std::ostream& out, const std::string& prefix,
           const std::vector<game::SettingSpec>& specs, bool flags) {
  out << "| key | type | default | allowed |" << (flags ? " option |" : "") << " what it is |\n";
  out << "|---|---|---|---|" << (flags ? "---|" : "") << "---|\n";
  for (const game::SettingSpec& spec : specs) {
    out << "| `" << prefix << spec.key << "` | " << Cell(game::SettingTypeName(spec)) << " | `"
        << game::FormatSetting(spec, spec.defaultValue) << "` | " << game::SettingRange(spec)
        << " |";
    if (flags) out << " " << (spec.flag.empty() ? "" : "`--" + spec.flag + "`") << " |";
    out << " " << Cell(spec.help) << " |\n";
  }
}

// The planners that read a block, as "dbug0, bug0+" (or "every planner").
std::string Readers(const std::string& path) {
  if (game::FindSettingsBlock(path)->everyPlanner) return "every planner";
  std::string names;
  for (const std::string& name : game::PlannerNames()) {
    for (const std::string& block : game::SettingsBlocksOf(game::PlannerOf(name))) {
      if (block == path) names += (names.empty() ? "" : ", ") + name;
    }
  }
  return names;
}

}  // namespace

CLI::App* AddSettingsCommand(CLI::App& app) {
  return app.add_subcommand("settings",
                            "Print every setting (planners', generators' and agent behaviours') "
                            "with its type, default, allowed values and help, and the limits of a "
                            "scenario, as Markdown");
}

int Settings() {
  std::ostream& out = std::cout;
  out << "# Settings\n\n"
         "Every setting dbugsim has, as its tables declare it: this page is the output of "
         "`dbugsim settings`\n(a test fails when the two differ). A planner's settings go in a "
         "scenario's `planner:` section\n(`planner.dbug0.population` is `planner: {dbug0: "
         "{population: ...}}`) or on the command line as\n`--set planner.KEY=VALUE`; a "
         "generator's parameters are `dbugsim generate FAMILY --set KEY=VALUE`;\nan agent "
         "behaviour's are keys of the agent in a scenario, a respawn rule's keys of\n"
         "`respawn: {parameters: ...}`.\n\n## Planners\n";
  for (const game::SettingsBlock* block : game::SettingsBlocks()) {
    out << "\n### " << block->path << "\n\nRead by: " << Readers(block->path) << ".\n\n";
    Table(out, block->path + ".", block->settings, true);
  }
  out << "\n## Scene generators\n";
  for (const std::string& name : game::GeneratorNames()) {
    const game::GeneratorDescriptor& family = game::GeneratorOf(name);
    out << "\n### " << name << "\n\n" << family.summary << ".\n\n";
    Table(out, "", family.parameters, false);
  }
  out << "\n## Agent behaviours\n";
  for (const std::string& name : game::AgentBehaviourNames()) {
    const game::AgentBehaviourDescriptor& behaviour = *game::FindAgentBehaviour(name);
    out << "\n### " << name << "\n\n" << behaviour.summary << ".\n";
    if (!behaviour.parameters.empty()) {
      out << "\n";
      Table(out, "", behaviour.parameters, false);
    }
  }
  out << "\n## Respawn rules\n";
  for (const std::string& name : game::RespawnRuleNames()) {
    const game::RespawnRuleDescriptor& rule = *game::FindRespawnRule(name);
    out << "\n### " << name << "\n\n" << rule.summary << ".\n\n";
    Table(out, "", rule.parameters, false);
  }
  out << "\n## Limits of a scenario\n\nThe loader refuses, naming the file and the place, a "
         "scenario (or its map) beyond any of these;\na real scene is far below each "
         "([scenario-format.md](scenario-format.md)).\n\n| what | at most |\n|---|---|\n";
  for (const game::ScenarioLimit& limit : game::ScenarioLimits()) {
    out << "| " << Cell(limit.what) << " | " << Cell(limit.limit) << " |\n";
  }
  return out ? 0 : 2;
}

}  // namespace cli
