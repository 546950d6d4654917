// A minimal sparse-set entity registry (EnTT's design): per component type a sparse array
// from entity index to a slot of a dense array, removal by swap-and-pop. Iteration is in
// ascending entity index so that every run visits entities in the same order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

#include "engine/assert.h"
#include "engine/entity.h"

namespace engine {

namespace detail {

/// Type-erased base of a component pool, so the registry can drop an entity's components.
class PoolBase {
 public:
  virtual ~PoolBase() = default;
  virtual bool Contains(std::uint32_t index) const = 0;
  virtual void Erase(std::uint32_t index) = 0;
};

/// Dense storage of one component type with a sparse index -> slot map.
template <typename T>
class Pool final : public PoolBase {
 public:
  static constexpr std::uint32_t kAbsent = UINT32_MAX;

  bool Contains(std::uint32_t index) const override {
    return index < m_sparse.size() && m_sparse[index] != kAbsent;
  }

  template <typename... Args>
  T& Emplace(std::uint32_t index, Args&&... args) {
    ENGINE_ASSERT(!Contains(index));
    if (index >= m_sparse.size()) m_sparse.resize(index + 1, kAbsent);
    m_sparse[index] = static_cast<std::uint32_t>(m_dense.size());
    m_denseIndex.push_back(index);
    if constexpr (std::is_aggregate_v<T>) {
      // Braces: clang 14 has no parenthesised aggregate initialisation (P0960).
      m_dense.push_back(T{std::forward<Args>(args)...});
    } else {
      m_dense.emplace_back(std::forward<Args>(args)...);
    }
    return m_dense.back();
  }

  void Erase(std::uint32_t index) override {
    ENGINE_ASSERT(Contains(index));
    const std::uint32_t slot = m_sparse[index];
    const std::uint32_t last = static_cast<std::uint32_t>(m_dense.size() - 1);
    if (slot != last) {
      m_dense[slot] = std::move(m_dense[last]);
      m_denseIndex[slot] = m_denseIndex[last];
      m_sparse[m_denseIndex[slot]] = slot;
    }
    m_dense.pop_back();
    m_denseIndex.pop_back();
    m_sparse[index] = kAbsent;
  }

  T& Get(std::uint32_t index) {
    ENGINE_ASSERT(Contains(index));
    return m_dense[m_sparse[index]];
  }
  const T& Get(std::uint32_t index) const {
    ENGINE_ASSERT(Contains(index));
    return m_dense[m_sparse[index]];
  }

  std::size_t Size() const { return m_dense.size(); }
  std::size_t SparseSize() const { return m_sparse.size(); }

 private:
  std::vector<std::uint32_t> m_sparse;
  std::vector<std::uint32_t> m_denseIndex;
  std::vector<T> m_dense;
};

}  // namespace detail

/// Owns entities and their components. Not thread-safe; one registry per simulation.
class Registry {
 public:
  /// Creates an entity, reusing the lowest free index so layouts stay reproducible.
  Entity Create() {
    if (!m_free.empty()) {
      std::pop_heap(m_free.begin(), m_free.end(), std::greater<>{});
      const std::uint32_t index = m_free.back();
      m_free.pop_back();
      m_alive[index] = true;
      return {index, m_generations[index]};
    }
    const auto index = static_cast<std::uint32_t>(m_generations.size());
    m_generations.push_back(0);
    m_alive.push_back(true);
    return {index, 0};
  }

  /// Destroys an entity and all its components. Not allowed while iterating (between ticks only).
  void Destroy(Entity entity) {
    ENGINE_ASSERT(m_iterating == 0);
    ENGINE_ASSERT(Valid(entity));
    for (auto& entry : m_pools) {
      if (entry.pool->Contains(entity.index)) entry.pool->Erase(entity.index);
    }
    m_alive[entity.index] = false;
    ++m_generations[entity.index];
    m_free.push_back(entity.index);
    std::push_heap(m_free.begin(), m_free.end(), std::greater<>{});
  }

  /// True if the handle names a live entity of this registry.
  bool Valid(Entity entity) const {
    return entity.index < m_generations.size() && m_alive[entity.index] &&
           m_generations[entity.index] == entity.generation;
  }

  /// Number of live entities.
  std::size_t Alive() const { return m_generations.size() - m_free.size(); }

  /// Adds a component of type T to a live entity that does not have one yet.
  template <typename T, typename... Args>
  T& Emplace(Entity entity, Args&&... args) {
    ENGINE_ASSERT(Valid(entity));
    return PoolFor<T>().Emplace(entity.index, std::forward<Args>(args)...);
  }

  /// Removes entity's component of type T.
  template <typename T>
  void Remove(Entity entity) {
    ENGINE_ASSERT(Valid(entity));
    PoolFor<T>().Erase(entity.index);
  }

  /// True if the entity has a component of type T.
  template <typename T>
  bool Has(Entity entity) const {
    const auto* pool = FindPool<T>();
    return Valid(entity) && pool != nullptr && pool->Contains(entity.index);
  }

  /// The entity's component of type T; the entity must have one.
  template <typename T>
  T& Get(Entity entity) {
    ENGINE_ASSERT(Valid(entity));
    return PoolFor<T>().Get(entity.index);
  }

  /// The entity's component of type T; the entity must have one.
  template <typename T>
  const T& Get(Entity entity) const {
    ENGINE_ASSERT(Valid(entity));
    const auto* pool = FindPool<T>();
    ENGINE_ASSERT(pool != nullptr);
    return pool->Get(entity.index);
  }

  /// The entity's component of type T, or nullptr.
  template <typename T>
  T* TryGet(Entity entity) {
    return Has<T>(entity) ? &PoolFor<T>().Get(entity.index) : nullptr;
  }

  /// Calls fn(entity, components&...) for every entity that has all of Ts, in ascending index.
  template <typename... Ts, typename Fn>
  void Each(Fn&& fn) {
    static_assert(sizeof...(Ts) > 0);
    // The pools are looked up once, not per entity.
    [&](detail::Pool<Ts>&... pools) {
      const std::size_t bound = std::min({pools.SparseSize()...});
      ++m_iterating;
      for (std::uint32_t index = 0; index < bound; ++index) {
        if ((pools.Contains(index) && ...)) {
          fn(Entity{index, m_generations[index]}, pools.Get(index)...);
        }
      }
      --m_iterating;
    }(PoolFor<Ts>()...);
  }

  /// Number of entities that have a component of type T.
  template <typename T>
  std::size_t Count() const {
    const auto* pool = FindPool<T>();
    return pool == nullptr ? 0 : pool->Size();
  }

 private:
  template <typename T>
  detail::Pool<T>& PoolFor() {
    if (detail::PoolBase* pool = Lookup(typeid(T))) return static_cast<detail::Pool<T>&>(*pool);
    m_pools.push_back({&typeid(T), std::make_unique<detail::Pool<T>>()});
    return static_cast<detail::Pool<T>&>(*m_pools.back().pool);
  }

  template <typename T>
  const detail::Pool<T>* FindPool() const {
    return static_cast<const detail::Pool<T>*>(Lookup(typeid(T)));
  }

  // A scan of a handful of component types. Within one binary typeid(T) is one object, so
  // addresses compare first; only a type named from another shared library needs its name
  // compared (what std::type_index hashes on every lookup).
  detail::PoolBase* Lookup(const std::type_info& type) const {
    for (const PoolEntry& entry : m_pools) {
      if (entry.type == &type) return entry.pool.get();
    }
    for (const PoolEntry& entry : m_pools) {
      if (*entry.type == type) return entry.pool.get();
    }
    return nullptr;
  }

  struct PoolEntry {
    const std::type_info* type;
    std::unique_ptr<detail::PoolBase> pool;
  };

  std::vector<std::uint32_t> m_generations;
  std::vector<bool> m_alive;
  std::vector<std::uint32_t> m_free;  // min-heap of free indices
  std::vector<PoolEntry> m_pools;     // in the order their types were first used
  int m_iterating = 0;
};

}  // namespace engine
