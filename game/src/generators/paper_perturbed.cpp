// `paper_perturbed`: the paper's scenario (method §4, Table I) with each obstacle's amplitude and
// phase drawn anew: amplitude a (1 + u f) and phase u' f 2 pi, u and u' uniform in [-1, 1],
// one pair per obstacle, so a circling obstacle still circles. f = 0 is the paper's scene.
#include <numbers>

#include "engine/decimal.h"
#include "game/core/settings_table.h"
#include "game/generators/generator.h"

namespace game {
namespace {

// One coordinate of Table I: constant + amplitude * wave(omega t), wave sin, cos or none.
struct Term {
  double constant;
  double amplitude = 0.0;
  const char* wave = nullptr;
  double omega = 0.0;
};
struct TableRow {
  Term x, y;
};
constexpr TableRow kTableI[] = {
    {{1.0}, {0.0, 0.1, "sin", 0.5}},   {{2.0, 0.2, "cos", 0.5}, {-0.2, 0.2, "sin", 0.5}},
    {{3.0}, {0.0, 0.1, "cos", 0.5}},   {{1.0, 0.5, "cos", 0.5}, {0.25}},
    {{3.0, 0.5, "sin", 0.5}, {-0.25}}, {{2.0, 2.0, "sin", 2.0}, {0.5}},
    {{2.0, 2.0, "cos", 2.0}, {-0.5}},
};

std::string ExpressionText(const Term& term, double scale, double phase) {
  if (term.wave == nullptr) return engine::ShortestDecimal(term.constant);
  return engine::ShortestDecimal(term.constant) + " + " +
         engine::ShortestDecimal(term.amplitude * scale) + "*" + term.wave + "(" +
         engine::ShortestDecimal(term.omega) + "*t + " + engine::ShortestDecimal(phase) + ")";
}

struct Perturbation {
  double fraction = 0.2;  ///< of each amplitude, and of a period for the phases
};

const ParameterTable<Perturbation> kParameters({bind::Real<Perturbation>(
    "fraction", &Perturbation::fraction, 0.0, 1.0,
    "how far amplitudes (a fraction of each) and phases (of a period) are moved")});

Scenario Make(const ParameterValues& parameters, Random& random, int index) {
  const double fraction = kParameters.Read(parameters).fraction;
  Scenario scene;
  scene.name = "paper_perturbed-" + std::to_string(index + 1);
  scene.dt = 0.03;
  scene.duration = 15.0;
  scene.goal = {{4.0, 0.0}, 0.01};
  for (const TableRow& row : kTableI) {
    const double scale = 1.0 + fraction * random.Uniform(-1.0, 1.0);
    const double phase = fraction * random.Uniform(-1.0, 1.0) * 2.0 * std::numbers::pi;
    scene.obstacles.push_back(
        ObstacleOf(CircleSpec{0.075}, Trajectory(Expression(ExpressionText(row.x, scale, phase)),
                                                 Expression(ExpressionText(row.y, scale, phase)))));
  }
  return scene;
}

[[maybe_unused]] const bool kRegistered = RegisterGenerator({
    "paper_perturbed",
    "the paper's scenario (Table I) with each obstacle's amplitude and phase perturbed",
    kParameters.Specs(),
    Make,
});

}  // namespace
}  // namespace game
