// A scene generator that lives only in the test tree, made as docs/extending.md says: its own
// file with a parameter table and a registration. Its scenes are a row of posts across the
// robot's way, each at a height drawn from the scene's engine.
#include "game/core/settings_table.h"
#include "game/generators/generator.h"

namespace {

struct Posts {
  int posts = 3;
  double gap = 1.0;  ///< m between posts along x
};

const game::ParameterTable<Posts> kParameters({
    game::bind::Integer<Posts>("posts", &Posts::posts, 0, 20, "how many posts"),
    game::bind::Real<Posts>("gap", &Posts::gap, 0.5, 5.0, "between posts along x, m"),
});

game::Scenario Make(const game::ParameterValues& parameters, game::Random& random, int index) {
  const Posts p = kParameters.Read(parameters);
  game::Scenario scene = game::LimitedRobotScene("posts-" + std::to_string(index + 1), 20.0,
                                                 {0.0, 0.0}, {(p.posts + 1) * p.gap, 0.0});
  for (int k = 1; k <= p.posts; ++k) {
    const engine::Pose2 at{k * p.gap, random.Uniform(-1.0, 1.0), 0.0};
    scene.obstacles.push_back(game::ObstacleOf(game::CircleSpec{0.1}, game::Trajectory(at)));
  }
  return scene;
}

[[maybe_unused]] const bool kRegistered = game::RegisterGenerator({
    "posts",
    "a row of posts across the robot's way (a test family)",
    kParameters.Specs(),
    Make,
});

}  // namespace
