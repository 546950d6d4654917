// Suites of scenes: what a benchmark runs its planners on.
#pragma once

#include <string>
#include <vector>

namespace game {

/// One scene of a suite.
struct SuiteScene {
  /// How episodes name it, whatever the suite's own path: its file as a suite file names it
  /// (a folder's files under the folder's name), its file name in a folder suite or alone, or
  /// FAMILY-sSEED-NNNN for a generated one.
  std::string id;
  std::string file;  ///< the file it is read from; empty for a generated scene
  std::string text;  ///< its YAML
  /// The path it is parsed as: its file, or for a generated scene id.yaml beside the suite file
  /// (messages name it; a map would be found from its folder).
  std::string path;
};

/// A list of scenes.
struct Suite {
  std::string name;
  std::vector<SuiteScene> scenes;
};

/// The *.yaml files of a folder, in name order: a folder of scenes. Throws engine::InputError
/// naming it if it cannot be read or holds none (a wrong path, most likely).
std::vector<std::string> SceneFilesIn(const std::string& folder);

/// Loads a suite from a folder (its *.yaml files in name order), a suite file (a mapping with
/// `suite:` and `scenes:`, each scene a file or folder relative to the suite file, or
/// `{generate: FAMILY, count: N, seed: S, parameters: {...}}`), or a scenario file (a suite of
/// one). Throws engine::InputError naming the file and place; scenes are checked when parsed.
Suite LoadSuite(const std::string& path);

}  // namespace game
