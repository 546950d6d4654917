// The sparse-set registry: handles, components, removal and deterministic iteration order.
#include "engine/registry.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

struct Position {
  double x = 0.0;
};
struct Tag {
  int value = 0;
};

TEST(Registry, StaleHandlesAreInvalidAfterDestroy) {
  engine::Registry registry;
  const engine::Entity first = registry.Create();
  registry.Destroy(first);
  EXPECT_FALSE(registry.Valid(first));
  const engine::Entity reused = registry.Create();
  EXPECT_EQ(reused.index, first.index);
  EXPECT_NE(reused.generation, first.generation);
  EXPECT_TRUE(registry.Valid(reused));
  EXPECT_FALSE(registry.Valid(first));
}

TEST(Registry, ComponentsFollowTheirEntityThroughSwapAndPop) {
  engine::Registry registry;
  std::vector<engine::Entity> entities;
  for (int i = 0; i < 5; ++i) {
    entities.push_back(registry.Create());
    registry.Emplace<Position>(entities.back(), Position{static_cast<double>(i)});
  }
  registry.Destroy(entities[1]);  // moves the last component into slot 1
  registry.Remove<Position>(entities[3]);
  EXPECT_EQ(registry.Get<Position>(entities[4]).x, 4.0);
  EXPECT_EQ(registry.Get<Position>(entities[0]).x, 0.0);
  EXPECT_FALSE(registry.Has<Position>(entities[3]));
  EXPECT_EQ(registry.Count<Position>(), 3u);
  EXPECT_EQ(registry.TryGet<Position>(entities[1]), nullptr);
}

TEST(Registry, EachVisitsEntitiesWithAllComponentsInAscendingIndex) {
  engine::Registry registry;
  std::vector<engine::Entity> entities;
  for (int i = 0; i < 6; ++i) entities.push_back(registry.Create());
  // Insert out of order so dense order differs from index order.
  for (int i : {5, 2, 0, 4, 3}) registry.Emplace<Position>(entities[i], Position{1.0 * i});
  for (int i : {4, 0, 5, 1}) registry.Emplace<Tag>(entities[i], Tag{i});
  std::vector<std::uint32_t> visited;
  registry.Each<Position, Tag>([&](engine::Entity e, Position& p, Tag& t) {
    EXPECT_EQ(p.x, static_cast<double>(t.value));
    visited.push_back(e.index);
  });
  EXPECT_EQ(visited, (std::vector<std::uint32_t>{0, 4, 5}));
}

TEST(Registry, CreateReusesTheLowestFreeIndex) {
  engine::Registry registry;
  std::vector<engine::Entity> entities;
  for (int i = 0; i < 4; ++i) entities.push_back(registry.Create());
  registry.Destroy(entities[3]);
  registry.Destroy(entities[1]);
  EXPECT_EQ(registry.Create().index, 1u);
  EXPECT_EQ(registry.Create().index, 3u);
  EXPECT_EQ(registry.Alive(), 4u);
}

}  // namespace
