// Suites of scenes: a folder, a suite file or one scenario.
#include "game/eval/suite.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "engine/file_input.h"
#include "game/generators/generator.h"
#include "scenario/yaml_reader.h"

namespace game {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxFileBytes = 1u << 20;  // as a scenario file
constexpr long long kMaxScenes = 100000;

std::string ReadScene(const std::string& file) {
  return engine::ReadFileBounded(file, kMaxFileBytes, "scenario file");
}

bool IsSuiteText(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["suite"].IsDefined();
  } catch (const YAML::Exception&) {
    return false;  // not YAML: the scenario loader says where
  }
}

class SuiteReader {
 public:
  SuiteReader(const std::string& file, Suite& suite) : m_file(file), m_suite(suite) {}

  void Read(const std::string& text) {
    const YAML::Node root = LoadYaml(text, m_file);
    MapReader top(root, m_file, "the suite", {"suite", "scenes"});
    m_suite.name = top.Text(top.Required("suite"), "suite");
    const YAML::Node scenes = top.Required("scenes");
    if (!scenes.IsSequence() || scenes.size() == 0) {
      top.Fail(scenes, "'scenes' must be a list of scene files, folders and generators");
    }
    for (const YAML::Node& item : scenes) {
      if (item.IsScalar()) {
        AddPath(top, item);
      } else {
        AddGenerated(item);
      }
    }
  }

 private:
  // A file or a folder, relative to the suite file's folder. A scene's id is its path as the
  // suite names it, so that it does not depend on how the suite's own path was spelled (a
  // relative path here, an absolute one in a cluster's job).
  void AddPath(const MapReader& top, const YAML::Node& item) {
    const fs::path named(item.Scalar());
    fs::path path = named;
    if (path.is_relative()) path = fs::path(m_file).parent_path() / path;
    std::error_code error;
    if (fs::is_directory(path, error)) {
      for (const std::string& file : SceneFilesIn(path.string())) {
        const fs::path id = (named / fs::path(file).filename()).lexically_normal();
        Add(item, id.string(), file, ReadScene(file), file);
      }
      return;
    }
    if (!fs::exists(path, error)) top.Fail(item, "no such scene file or folder: " + path.string());
    const std::string file = path.string();
    const std::string text = ReadScene(file);
    if (IsSuiteText(text)) top.Fail(item, file + " is a suite; suites do not hold suites");
    Add(item, named.lexically_normal().string(), file, text, file);
  }

  void AddGenerated(const YAML::Node& item) {
    const MapReader entry(item, m_file, "a generated part of the suite",
                          {"generate", "count", "seed", "parameters"});
    const YAML::Node familyNode = entry.Required("generate");
    const std::vector<std::string> families = GeneratorNames();
    const std::string name = entry.Choice(familyNode, "generate", families);
    const GeneratorDescriptor& family = GeneratorOf(name);
    const YAML::Node countNode = entry.Required("count");
    const long long count = entry.Integer(countNode, "count");
    if (count < 1 || count > kMaxScenes) {
      entry.Fail(countNode, "'count' must be between 1 and " + std::to_string(kMaxScenes));
    }
    std::uint64_t seed = 1;
    if (const YAML::Node seedNode = entry.Optional("seed"); seedNode.IsDefined()) {
      if (!family.seeded) {
        entry.Fail(seedNode, name + "'s scenes are drawn from seeds of their own: no 'seed' here");
      }
      if (!seedNode.IsScalar() || !YAML::convert<std::uint64_t>::decode(seedNode, seed) ||
          seedNode.Scalar().starts_with("-")) {
        entry.Fail(seedNode, "'seed' must be a whole number from 0 to 2^64 - 1");
      }
    }
    ParameterValues parameters(family.parameters);
    if (const YAML::Node given = entry.Optional("parameters"); given.IsDefined()) {
      const MapReader table(given, m_file, "the parameters of " + name, Keys(family));
      for (const auto& parameter : given) {
        if (!parameter.second.IsScalar()) table.Fail(parameter.second, "must be a single value");
        if (auto problem = parameters.Set(parameter.first.Scalar(), parameter.second.Scalar())) {
          table.Fail(parameter.second, *problem);
        }
      }
    }
    const int digits = std::max(4, static_cast<int>(std::to_string(count).size()));
    for (int i = 0; i < count; ++i) {
      std::string number = std::to_string(i + 1);
      const std::string id = name + (family.seeded ? "-s" + std::to_string(seed) : "") + "-" +
                             std::string(static_cast<std::size_t>(digits) - number.size(), '0') +
                             number;
      const std::string path = (fs::path(m_file).parent_path() / (id + ".yaml")).string();
      std::string text;
      try {
        text = GenerateScene(family, parameters, seed, i, static_cast<int>(count), path);
      } catch (const GeneratorError& problem) {
        entry.Fail(item, problem.what());
      }
      Add(item, id, "", text, path);
    }
  }

  static std::vector<std::string> Keys(const GeneratorDescriptor& family) {
    std::vector<std::string> keys;
    for (const SettingSpec& spec : family.parameters) keys.push_back(spec.key);
    return keys;
  }

  void Add(const YAML::Node& item, std::string id, std::string file, std::string text,
           std::string path) {
    if (!m_ids.insert(id).second) {
      const Place place = PlaceOf(item);
      throw engine::InputError(m_file, place.line, place.column,
                               "scene " + id + " is in the suite twice");
    }
    if (static_cast<long long>(m_suite.scenes.size()) >= kMaxScenes) {
      const Place place = PlaceOf(item);
      throw engine::InputError(m_file, place.line, place.column,
                               "a suite holds at most " + std::to_string(kMaxScenes) + " scenes");
    }
    m_suite.scenes.push_back({std::move(id), std::move(file), std::move(text), std::move(path)});
  }

  std::string m_file;
  Suite& m_suite;
  std::set<std::string> m_ids;
};

}  // namespace

std::vector<std::string> SceneFilesIn(const std::string& folder) {
  std::error_code error;
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".yaml" && !entry.is_directory()) {
      found.push_back(entry.path().string());
    }
  }
  if (error) throw engine::InputError(folder, 0, 0, "cannot read the folder: " + error.message());
  if (found.empty()) throw engine::InputError(folder, 0, 0, "the folder holds no .yaml files");
  std::sort(found.begin(), found.end());
  return found;
}

Suite LoadSuite(const std::string& path) {
  Suite suite;
  std::error_code error;
  if (fs::is_directory(path, error)) {
    suite.name = fs::path(path).lexically_normal().filename().string();
    if (suite.name.empty()) {
      suite.name = fs::path(path).lexically_normal().parent_path().filename().string();
    }
    for (const std::string& file : SceneFilesIn(path)) {
      suite.scenes.push_back({fs::path(file).filename().string(), file, ReadScene(file), file});
    }
    return suite;
  }
  const std::string text = ReadScene(path);
  if (IsSuiteText(text)) {
    SuiteReader(path, suite).Read(text);
    return suite;
  }
  suite.name = fs::path(path).stem().string();
  suite.scenes.push_back({fs::path(path).filename().string(), path, text, path});
  return suite;
}

}  // namespace game
