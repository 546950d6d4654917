// SARL's rotation, value network and action choice (game/planners/sarl_network.h).
#include "game/planners/sarl_network.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "engine/assert.h"

// The weights, float32 little-endian, built in from assets/models/sarl/rl_model.f32 (CMake,
// tools/embed.cmake).
extern const unsigned char kSarlWeights[];
extern const std::size_t kSarlWeightsSize;

namespace game::sarl {

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vector = Eigen::VectorXd;

// numpy.linalg.norm of two numbers, as CrowdNav measures distances: the square root of their
// squares' sum (std::hypot may differ in the last bit, which decides at a threshold).
double Norm(double x, double y) { return std::sqrt(x * x + y * y); }

struct Layer {
  Matrix weight;  // outputs x inputs
  Vector bias;
};

// policy.config, [sarl]: mlp1_dims 150, 100; mlp2_dims 100, 50; attention_dims 100, 100, 1;
// mlp3_dims 150, 100, 100, 1; input 13 (cadrl.py: joint_state_dim 6 + 7) and the self state's
// 6 first features (self_state_dim).
constexpr int kInput = 13, kSelf = 6;
struct Network {
  Layer mlp1[2], mlp2[2], attention[3], mlp3[4];
};

Layer ReadLayer(const unsigned char*& at, const unsigned char* end, int inputs, int outputs) {
  Layer layer{Matrix(outputs, inputs), Vector(outputs)};
  const auto read = [&](double& value) {
    ENGINE_ASSERT(end - at >= 4);
    std::uint32_t bits =
        static_cast<std::uint32_t>(at[0]) | static_cast<std::uint32_t>(at[1]) << 8 |
        static_cast<std::uint32_t>(at[2]) << 16 | static_cast<std::uint32_t>(at[3]) << 24;
    float number;
    std::memcpy(&number, &bits, sizeof number);
    value = number;
    at += 4;
  };
  for (int r = 0; r < outputs; ++r) {
    for (int c = 0; c < inputs; ++c) read(layer.weight(r, c));
  }
  for (int r = 0; r < outputs; ++r) read(layer.bias(r));
  return layer;
}

const Network& Trained() {
  static const Network network = [] {
    Network n;
    const unsigned char* at = kSarlWeights;
    const unsigned char* end = kSarlWeights + kSarlWeightsSize;
    n.mlp1[0] = ReadLayer(at, end, kInput, 150);
    n.mlp1[1] = ReadLayer(at, end, 150, 100);
    n.mlp2[0] = ReadLayer(at, end, 100, 100);
    n.mlp2[1] = ReadLayer(at, end, 100, 50);
    n.attention[0] = ReadLayer(at, end, 200, 100);
    n.attention[1] = ReadLayer(at, end, 100, 100);
    n.attention[2] = ReadLayer(at, end, 100, 1);
    n.mlp3[0] = ReadLayer(at, end, kSelf + 50, 150);
    n.mlp3[1] = ReadLayer(at, end, 150, 100);
    n.mlp3[2] = ReadLayer(at, end, 100, 100);
    n.mlp3[3] = ReadLayer(at, end, 100, 1);
    ENGINE_ASSERT(at == end);  // the built-in file is this network's, every byte
    return n;
  }();
  return network;
}

// One layer on a batch of rows: rows x inputs -> rows x outputs.
Matrix Apply(const Layer& layer, const Matrix& x) {
  Matrix y = x * layer.weight.transpose();
  y.rowwise() += layer.bias.transpose();
  return y;
}
Matrix Relu(Matrix x) { return x.cwiseMax(0.0); }

// cadrl.py, mlp: a ReLU between layers, and after the last one only where last_relu is set.
template <std::size_t N>
Matrix Mlp(const Layer (&layers)[N], Matrix x, bool lastRelu) {
  for (std::size_t k = 0; k < N; ++k) {
    x = Apply(layers[k], x);
    if (k + 1 < N || lastRelu) x = Relu(std::move(x));
  }
  return x;
}

// sarl.py, ValueNetwork.forward on a batch of states of n humans each: row s n + i of rows is
// human i of state s. One matrix product a layer for the whole batch.
Vector Values(const Matrix& rows, Eigen::Index n) {
  const Network& net = Trained();
  const Eigen::Index states = rows.rows() / n;
  const Matrix embedded = Mlp(net.mlp1, rows, true);       // e_i, (states n) x 100
  const Matrix features = Mlp(net.mlp2, embedded, false);  // h_i, x 50
  Matrix global(states, embedded.cols());                  // the mean e of each state
  for (Eigen::Index s = 0; s < states; ++s) {
    global.row(s) = embedded.middleRows(s * n, n).colwise().mean();
  }
  // The attention's first layer on [e_i, global]: its two halves of columns apply to each.
  const Layer& first = net.attention[0];
  const Eigen::Index half = embedded.cols();
  Matrix hidden = embedded * first.weight.leftCols(half).transpose();
  const Matrix shared = global * first.weight.rightCols(half).transpose();
  for (Eigen::Index r = 0; r < hidden.rows(); ++r) {
    hidden.row(r) += shared.row(r / n) + first.bias.transpose();
  }
  hidden = Relu(std::move(hidden));
  hidden = Relu(Apply(net.attention[1], hidden));
  const Matrix scores = Apply(net.attention[2], hidden);
  Matrix joint(states, kSelf + features.cols());
  for (Eigen::Index s = 0; s < states; ++s) {
    // Softmax as CrowdNav masks it: exp(score), zero where the score is.
    Vector weights(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double score = scores(s * n + i, 0);
      weights(i) = std::exp(score) * (score != 0.0 ? 1.0 : 0.0);
    }
    weights /= weights.sum();
    joint.row(s) << rows.row(s * n).leftCols(kSelf),
        (features.middleRows(s * n, n).transpose() * weights).transpose();
  }
  return Mlp(net.mlp3, joint, false).col(0);
}

}  // namespace

Features Rotate(const RobotState& r, const HumanState& h, bool holonomic) {
  // cadrl.py, rotate: the frame's x axis from the robot to its goal.
  const double dx = r.gx - r.px, dy = r.gy - r.py;
  const double rot = std::atan2(dy, dx);
  const double c = std::cos(rot), s = std::sin(rot);
  const double ax = r.px - h.px, ay = r.py - h.py;
  return {Norm(dx, dy),
          r.vPref,
          holonomic ? 0.0 : r.theta - rot,
          r.radius,
          r.vx * c + r.vy * s,
          r.vy * c - r.vx * s,
          (h.px - r.px) * c + (h.py - r.py) * s,
          (h.py - r.py) * c - (h.px - r.px) * s,
          h.vx * c + h.vy * s,
          h.vy * c - h.vx * s,
          h.radius,
          Norm(ax, ay),
          r.radius + h.radius};
}

double Value(std::span<const Features> humans) {
  ENGINE_ASSERT(!humans.empty());
  Matrix rows(static_cast<Eigen::Index>(humans.size()), kInput);
  for (std::size_t i = 0; i < humans.size(); ++i) {
    rows.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Vector>(humans[i].data(), kInput);
  }
  return Values(rows, rows.rows())(0);
}

std::vector<double> ActionSpeeds(double vPref) {
  constexpr int kSpeeds = 5;  // policy.config, [action_space]
  std::vector<double> speeds;
  for (int i = 0; i < kSpeeds; ++i)
    speeds.push_back((std::exp((i + 1.0) / kSpeeds) - 1.0) / (std::numbers::e - 1.0) * vPref);
  return speeds;
}

std::vector<Velocity> HolonomicActions(double vPref) {
  const std::vector<double> speeds = ActionSpeeds(vPref);
  std::vector<Velocity> actions{{0.0, 0.0}};
  for (int k = 0; k < kActionRotations; ++k) {
    // np.linspace(0, 2 pi, 16, endpoint=False): k times the step 2 pi / 16.
    const double rotation = k * (2.0 * std::numbers::pi / kActionRotations);
    for (const double speed : speeds)
      actions.push_back({speed * std::cos(rotation), speed * std::sin(rotation)});
  }
  return actions;
}

namespace {

// multi_human_rl.py, compute_reward, with its constants: a collision -0.25, the goal 1, and
// (dmin - 0.2) 0.5 dt within the discomfort distance of 0.2 m.
double Reward(const RobotState& robot, std::span<const HumanState> humans, double timeStep) {
  double dmin = INFINITY;
  for (const HumanState& h : humans) {
    const double dist = Norm(robot.px - h.px, robot.py - h.py) - robot.radius - h.radius;
    if (dist < 0.0) return -0.25;
    dmin = std::min(dmin, dist);
  }
  if (Norm(robot.px - robot.gx, robot.py - robot.gy) < robot.radius) return 1.0;
  if (dmin < 0.2) return (dmin - 0.2) * 0.5 * timeStep;
  return 0.0;
}

}  // namespace

Decision Decide(const RobotState& robot, std::span<const HumanState> humans, double timeStep) {
  // policy.py, reach_destination: at the goal it stops.
  if (Norm(robot.py - robot.gy, robot.px - robot.gx) < robot.radius) return {};
  constexpr double kGamma = 0.9;  // policy.config, [rl] gamma
  const double discount = std::pow(kGamma, timeStep * robot.vPref);
  std::vector<HumanState> next(humans.begin(), humans.end());
  for (HumanState& h : next) {  // propagate: each human on at its own velocity
    h.px += h.vx * timeStep;
    h.py += h.vy * timeStep;
  }
  const std::vector<Velocity> actions = HolonomicActions(robot.vPref);
  const auto n = static_cast<Eigen::Index>(next.size());
  ENGINE_ASSERT(n > 0);
  Matrix rows(static_cast<Eigen::Index>(actions.size()) * n, kInput);
  std::vector<double> rewards;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    RobotState moved = robot;  // propagate, holonomic: the action is the new velocity
    moved.px += actions[a].vx * timeStep;
    moved.py += actions[a].vy * timeStep;
    moved.vx = actions[a].vx;
    moved.vy = actions[a].vy;
    for (Eigen::Index k = 0; k < n; ++k) {
      const Features f = Rotate(moved, next[static_cast<std::size_t>(k)], true);
      rows.row(static_cast<Eigen::Index>(a) * n + k) = Eigen::Map<const Vector>(f.data(), kInput);
    }
    rewards.push_back(Reward(moved, next, timeStep));
  }
  const Vector values = Values(rows, n);
  Decision decision;
  double best = -INFINITY;
  for (std::size_t a = 0; a < actions.size(); ++a) {
    const double value = rewards[a] + discount * values(static_cast<Eigen::Index>(a));
    decision.values.push_back(value);
    if (value > best) {
      best = value;
      decision.action = a;
    }
  }
  decision.velocity = actions[decision.action];
  return decision;
}

}  // namespace game::sarl
