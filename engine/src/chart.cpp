// Charts for reports.
#include "engine/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

namespace engine {

namespace {

constexpr Colour kWhite{255, 255, 255};
constexpr Colour kInk{20, 20, 20};
constexpr Colour kGrid{225, 225, 225};
constexpr Colour kFill{31, 119, 180};
constexpr Colour kWhisker{60, 60, 60};

constexpr double kLeft = 78, kRight = 20, kTop = 44, kBottom = 70, kPlotHeight = 300;
constexpr double kGroupWidth = 96;

// An axis from lo to hi, mapped to pixel rows, with ticks at round values.
struct Axis {
  double lo, hi;
  bool logarithmic;
  double Row(double value) const {
    const double f = logarithmic
                         ? (std::log10(value) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                         : (value - lo) / (hi - lo);
    return kTop + kPlotHeight * (1.0 - std::clamp(f, 0.0, 1.0));
  }
  std::vector<double> Ticks() const {
    std::vector<double> ticks;
    if (logarithmic) {
      for (double d = std::floor(std::log10(lo)); d <= std::ceil(std::log10(hi)); d += 1.0) {
        const double value = std::pow(10.0, d);
        if (value >= lo * (1 - 1e-9) && value <= hi * (1 + 1e-9)) ticks.push_back(value);
      }
      return ticks;
    }
    // 1, 2 or 5 times a power of ten, about five ticks.
    const double raw = (hi - lo) / 5.0;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = power;
    for (const double m : {1.0, 2.0, 5.0, 10.0}) {
      if (m * power >= raw) {
        step = m * power;
        break;
      }
    }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) {
      ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
    }
    return ticks;
  }
};

std::string TickLabel(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The frame of a chart with groups columns: title, gridlines and tick labels, the y label and the
// group labels (cut to fit).
std::unique_ptr<Canvas> Frame(const std::string& title, const std::string& yLabel, const Axis& axis,
                              const std::vector<std::string>& labels) {
  const double width = kLeft + kRight + kGroupWidth * std::max<std::size_t>(labels.size(), 1);
  auto frame = std::make_unique<Canvas>(static_cast<int>(width),
                                        static_cast<int>(kTop + kPlotHeight + kBottom));
  Canvas& canvas = *frame;
  canvas.Clear(kWhite);
  canvas.Text(title, {width / 2, 10}, 15, kInk, TextAlign::Centre);
  for (const double tick : axis.Ticks()) {
    const double y = axis.Row(tick);
    canvas.Line({kLeft, y}, {width - kRight, y}, 1, kGrid);
    canvas.Text(TickLabel(tick), {kLeft - 6, y - 7}, 11, kInk, TextAlign::Right);
  }
  canvas.Line({kLeft, kTop}, {kLeft, kTop + kPlotHeight}, 1, kInk);
  canvas.Line({kLeft, kTop + kPlotHeight}, {width - kRight, kTop + kPlotHeight}, 1, kInk);
  canvas.Text(yLabel, {6, kTop - 22}, 11, kInk);
  for (std::size_t i = 0; i < labels.size(); ++i) {
    std::string label = labels[i];
    if (label.size() > 13) label = label.substr(0, 12) + ".";
    canvas.Text(label,
                {kLeft + kGroupWidth * (static_cast<double>(i) + 0.5), kTop + kPlotHeight + 8}, 12,
                kInk, TextAlign::Centre);
  }
  return frame;
}

double Quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

}  // namespace

Image BarChart(const std::string& title, const std::string& yLabel, const std::vector<Bar>& bars,
               double yMax) {
  const Axis axis{0.0, yMax, false};
  std::vector<std::string> labels;
  for (const Bar& bar : bars) labels.push_back(bar.label);
  const auto frame = Frame(title, yLabel, axis, labels);
  Canvas& canvas = *frame;
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const double centre = kLeft + kGroupWidth * (static_cast<double>(i) + 0.5);
    const double top = axis.Row(bars[i].value), bottom = axis.Row(0.0);
    const Vec2 corners[] = {
        {centre - 28, top}, {centre + 28, top}, {centre + 28, bottom}, {centre - 28, bottom}};
    if (bottom - top > 0.5) canvas.FillConvex(corners, kFill);
    const double lo = axis.Row(bars[i].lower), hi = axis.Row(bars[i].upper);
    canvas.Line({centre, lo}, {centre, hi}, 2, kWhisker);
    canvas.Line({centre - 10, lo}, {centre + 10, lo}, 2, kWhisker);
    canvas.Line({centre - 10, hi}, {centre + 10, hi}, 2, kWhisker);
    char value[32];
    std::snprintf(value, sizeof value, "%.3g", bars[i].value);
    canvas.Text(value, {centre, top - 18}, 11, kInk, TextAlign::Centre);
  }
  return canvas.Snapshot();
}

std::optional<BoxSummary> SummariseBox(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  BoxSummary box;
  box.q1 = Quantile(values, 0.25);
  box.median = Quantile(values, 0.5);
  box.q3 = Quantile(values, 0.75);
  const double reach = 1.5 * (box.q3 - box.q1);
  box.lowWhisker = box.q1;
  box.highWhisker = box.q3;
  for (const double v : values) {
    if (v < box.q1 - reach || v > box.q3 + reach) {
      box.outliers.push_back(v);
    } else {
      box.lowWhisker = std::min(box.lowWhisker, v);
      box.highWhisker = std::max(box.highWhisker, v);
    }
  }
  return box;
}

Image BoxPlot(const std::string& title, const std::string& yLabel,
              const std::vector<BoxGroup>& groups, bool logarithmic) {
  std::vector<std::vector<double>> kept;
  double lo = INFINITY, hi = -INFINITY;
  for (const BoxGroup& group : groups) {
    kept.emplace_back();
    for (const double v : group.values) {
      if (!std::isfinite(v) || (logarithmic && v <= 0.0)) continue;
      kept.back().push_back(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!std::isfinite(lo)) lo = logarithmic ? 1.0 : 0.0, hi = logarithmic ? 10.0 : 1.0;
  Axis axis{lo, hi, logarithmic};
  if (logarithmic) {
    axis.lo = std::pow(10.0, std::floor(std::log10(lo)));
    axis.hi = std::pow(10.0, std::ceil(std::log10(hi)));
    if (axis.hi <= axis.lo) axis.hi = axis.lo * 10.0;
  } else {
    const double margin = hi > lo ? 0.05 * (hi - lo) : std::max(1.0, std::abs(hi)) * 0.1;
    axis.lo = lo >= 0.0 && lo - margin < 0.0 ? 0.0 : lo - margin;
    axis.hi = hi + margin;
  }
  std::vector<std::string> labels;
  for (const BoxGroup& group : groups) labels.push_back(group.label);
  const auto frame = Frame(title, yLabel, axis, labels);
  Canvas& canvas = *frame;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const auto box = SummariseBox(kept[i]);
    if (!box) continue;
    const double centre = kLeft + kGroupWidth * (static_cast<double>(i) + 0.5);
    const double top = axis.Row(box->q3), bottom = axis.Row(box->q1);
    const Vec2 corners[] = {
        {centre - 26, top}, {centre + 26, top}, {centre + 26, bottom}, {centre - 26, bottom}};
    canvas.FillConvex(corners, Colour{174, 199, 232});
    canvas.Polyline(std::vector<Vec2>{corners[0], corners[1], corners[2], corners[3], corners[0]},
                    1.5, kWhisker);
    canvas.Line({centre - 26, axis.Row(box->median)}, {centre + 26, axis.Row(box->median)}, 3,
                kInk);
    canvas.Line({centre, top}, {centre, axis.Row(box->highWhisker)}, 1.5, kWhisker);
    canvas.Line({centre, bottom}, {centre, axis.Row(box->lowWhisker)}, 1.5, kWhisker);
    for (const double w : {box->lowWhisker, box->highWhisker}) {
      canvas.Line({centre - 12, axis.Row(w)}, {centre + 12, axis.Row(w)}, 1.5, kWhisker);
    }
    for (const double v : box->outliers) canvas.FillCircle({centre, axis.Row(v)}, 2.2, kWhisker);
    canvas.Text("n=" + std::to_string(kept[i].size()), {centre, kTop + kPlotHeight + 26}, 10, kInk,
                TextAlign::Centre);
  }
  return canvas.Snapshot();
}

}  // namespace engine
