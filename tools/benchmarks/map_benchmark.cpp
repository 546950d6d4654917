// Maps: loading a floor plan of N x N cells (PGM to merged rectangles and their trees), and
// one nearest-obstacle query, a ray and a swept segment against it, for N = 250 .. 2000, and
// the swept gap of a robot sliding inside a wall. The
// load should stay under a second at N = 1000; the queries should grow like log N, not N^2
// (compare their times across N: from 250 to 2000 the cells grow 64-fold).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "engine/geometry.h"
#include "game/scenario/map_file.h"

namespace {

namespace fs = std::filesystem;

// A floor plan: outer walls, a wall every 40 cells across each way with two doors in each
// span, and furniture blocks; 0.05 m cells. Written once per size.
std::string FloorPlan(int n) {
  const fs::path dir =
      fs::temp_directory_path() / ("dbugsim_map_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path pgm = dir / ("floor" + std::to_string(n) + ".pgm");
  const fs::path yaml = dir / ("floor" + std::to_string(n) + ".yaml");
  if (fs::exists(yaml)) return yaml.string();
  std::vector<unsigned char> pixels(static_cast<std::size_t>(n) * n, 254);
  auto set = [&](int i, int j) {
    if (i >= 0 && j >= 0 && i < n && j < n) pixels[static_cast<std::size_t>(j) * n + i] = 0;
  };
  std::mt19937 random(1);
  for (int k = 0; k < n; ++k) {
    for (int w = 0; w < 2; ++w) {
      set(k, w), set(k, n - 1 - w), set(w, k), set(n - 1 - w, k);
    }
    for (int line = 40; line < n - 1; line += 40) {
      if (k % 40 < 8 || (k % 40 > 20 && k % 40 < 26)) continue;  // doors
      set(k, line), set(k, line + 1), set(line, k), set(line + 1, k);
    }
  }
  for (int block = 0; block < n * n / 4000; ++block) {
    const int x = static_cast<int>(random() % n), y = static_cast<int>(random() % n);
    for (int j = 0; j < 12; ++j) {
      for (int i = 0; i < 20; ++i) set(x + i, y + j);
    }
  }
  std::ofstream(pgm, std::ios::binary) << "P5\n"
                                       << n << " " << n << "\n255\n"
                                       << std::string(pixels.begin(), pixels.end());
  std::ofstream(yaml) << "image: " << pgm.filename().string()
                      << "\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  return yaml.string();
}

void BM_LoadMap(benchmark::State& state) {
  const std::string path = FloorPlan(static_cast<int>(state.range(0)));
  std::size_t rectangles = 0;
  for (auto _ : state) {
    const game::LoadedMap map = game::LoadMap(path);
    rectangles = map.grid->Rectangles().size();
    benchmark::DoNotOptimize(rectangles);
  }
  state.counters["cells"] = static_cast<double>(state.range(0) * state.range(0));
  state.counters["rectangles"] = static_cast<double>(rectangles);
}
BENCHMARK(BM_LoadMap)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

// Queries from random free points all over the map.
template <class Query>
void RunQueries(benchmark::State& state, const Query& query) {
  const game::LoadedMap map = game::LoadMap(FloorPlan(static_cast<int>(state.range(0))));
  const engine::OccupancyGrid& grid = *map.grid;
  const double side = static_cast<double>(grid.Width()) * grid.Resolution();
  std::mt19937_64 random(2);
  std::uniform_real_distribution<double> at(0.0, side), angle(-3.14159, 3.14159);
  std::vector<std::pair<engine::Vec2, double>> points;
  while (points.size() < 4096) {
    const engine::Vec2 p{at(random), at(random)};
    if (grid.SignedDistance(p) > 0.0) points.push_back({p, angle(random)});
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [p, a] = points[k++ % points.size()];
    benchmark::DoNotOptimize(query(grid, p, a));
  }
}

void BM_Nearest(benchmark::State& state) {
  RunQueries(state, [](const engine::OccupancyGrid& grid, engine::Vec2 p, double) {
    return grid.SignedDistance(p);
  });
}
BENCHMARK(BM_Nearest)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000);

// A lidar beam of 10 m.
void BM_Ray(benchmark::State& state) {
  RunQueries(state, [](const engine::OccupancyGrid& grid, engine::Vec2 p, double a) {
    return grid.RayDistance(p, {std::cos(a), std::sin(a)}, 10.0);
  });
}
BENCHMARK(BM_Ray)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000);

// One tick of a robot at 1 m/s.
void BM_SweptSegment(benchmark::State& state) {
  RunQueries(state, [](const engine::OccupancyGrid& grid, engine::Vec2 p, double a) {
    return grid.SegmentDistance(p, p + 0.03 * engine::Vec2{std::cos(a), std::sin(a)});
  });
}
BENCHMARK(BM_SweptSegment)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000);

// The swept gap of a tick on which the robot slides along inside a wall of the map, 2 cm
// deep, as a robot pushed into a wall does: a flat minimum, which Lipschitz bounds alone
// settle only after millions of halvings; the depth bound settles it at once.
void BM_SweptInsideWall(benchmark::State& state) {
  const game::LoadedMap map = game::LoadMap(FloorPlan(static_cast<int>(state.range(0))));
  const engine::Shape shape = engine::GridShape{map.grid};
  // The outer wall along the bottom is 2 cells (0.1 m) thick: 0.08 m up is 2 cm inside.
  const engine::Vec2 from{5.0, 0.08}, to{5.03, 0.08};
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        engine::SweptGap(from, to, 0.075, shape, engine::Pose2{}, engine::Pose2{}));
  }
}
BENCHMARK(BM_SweptInsideWall)->Arg(250)->Arg(2000);

}  // namespace

BENCHMARK_MAIN();
