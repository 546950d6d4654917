// Charts for reports, drawn on a Canvas: bars with interval whiskers, and box plots (linear or
// logarithmic axis).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/canvas.h"

namespace engine {

/// One bar: its value and an interval drawn as a whisker.
struct Bar {
  std::string label;
  double value = 0.0;
  double lower = 0.0, upper = 0.0;
};

/// Bars on an axis from 0 to yMax, titled, with the y axis labelled.
Image BarChart(const std::string& title, const std::string& yLabel, const std::vector<Bar>& bars,
               double yMax);

/// One box of a box plot: values of a group (none draws no box, only its label).
struct BoxGroup {
  std::string label;
  std::vector<double> values;
};

/// The five numbers a box shows (J. W. Tukey, "Exploratory Data Analysis", 1977): quartiles by
/// linear interpolation between order statistics, whiskers at the most extreme values within
/// 1.5 interquartile ranges of the box; values beyond are outliers.
struct BoxSummary {
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double lowWhisker = 0.0, highWhisker = 0.0;
  std::vector<double> outliers;
};
std::optional<BoxSummary> SummariseBox(std::vector<double> values);

/// A box per group, titled; a logarithmic axis needs positive values (others are left out).
Image BoxPlot(const std::string& title, const std::string& yLabel,
              const std::vector<BoxGroup>& groups, bool logarithmic = false);

}  // namespace engine
