// What self-registering extension points (scene generators, agent behaviours) keep: their
// descriptors by name, each added once at static initialisation, at stable addresses.
#pragma once

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace game {

/// Descriptors of one kind, each with a `name`; `kind` names them in the error for a name added
/// twice (a programming error).
template <typename Descriptor>
class NamedRegistry {
 public:
  explicit NamedRegistry(const char* kind) : m_kind(kind) {}

  void Add(Descriptor descriptor) {
    if (Find(descriptor.name) != nullptr) {
      throw std::logic_error(std::string(m_kind) + " '" + descriptor.name + "' registered twice");
    }
    m_descriptors.push_back(std::make_unique<Descriptor>(std::move(descriptor)));
  }

  /// The descriptor of that name, or nullptr.
  const Descriptor* Find(std::string_view name) const {
    for (const auto& descriptor : m_descriptors) {
      if (descriptor->name == name) return descriptor.get();
    }
    return nullptr;
  }

  /// Every name, sorted.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& descriptor : m_descriptors) names.push_back(descriptor->name);
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  const char* m_kind;
  std::vector<std::unique_ptr<Descriptor>> m_descriptors;
};

}  // namespace game
