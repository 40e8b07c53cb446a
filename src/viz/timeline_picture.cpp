#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <set>

#include "geometry/mission_time.hpp"
#include "viz/palette.hpp"
#include "viz/pictures.hpp"

namespace mba::viz {

namespace {

constexpr double kLabelWidth = 230.0;
constexpr double kPlotWidth = 1100.0;
constexpr double kTop = 70.0;
constexpr double kLane = 24.0;
constexpr double kLegend = 80.0;
constexpr double kRight = 30.0;

std::vector<const TaskLane*> lanes_of(const RunRecord& run) {
  std::vector<const TaskLane*> lanes;
  for (const auto& t : run.tasks) {
    if (t.in_trace) lanes.push_back(&t);
  }
  return lanes;
}

// A tick every 30 s, 1, 2, 5, 10 or 20 minutes: whichever gives at most 15.
double tick_step(double duration) {
  for (double step : {30.0, 60.0, 120.0, 300.0, 600.0, 1200.0}) {
    if (duration / step <= 15.0) return step;
  }
  return 3600.0;
}

}  // namespace

Size timeline_size(const RunRecord& run) {
  return {kLabelWidth + kPlotWidth + kRight, kTop + kLane * static_cast<double>(lanes_of(run).size() + 1) + kLegend};
}

void draw_timeline(const RunRecord& run, Canvas& c) {
  const auto lanes = lanes_of(run);
  const double end = std::max(run.end, 1.0);
  const auto x_of = [&](double t) { return kLabelWidth + kPlotWidth * t / end; };
  const Colour ink{"#222222", 1.0};
  const Colour grid{"#cccccc", 1.0};
  const Size size = timeline_size(run);
  c.text({16, 22}, fmt::format("{} — tasks over time", run.scenario), 14, ink, Anchor::Start, true);

  // Time axis, with a vertical line at each tick.
  const double axis = kTop - 14;
  const double bottom = kTop + kLane * static_cast<double>(lanes.size() + 1);
  for (double t = 0.0; t <= end + 1e-9; t += tick_step(end)) {
    c.line({x_of(t), axis}, {x_of(t), bottom}, grid, 1.0);
    c.text({x_of(t), axis - 4}, format_mm_ss(at_seconds(t)), 11, ink, Anchor::Middle);
  }

  // The planner lane: switches and calls as marks.
  const double planner_y = kTop;
  c.text({kLabelWidth - 8, planner_y + 15}, "planner", 12, ink, Anchor::End, true);
  double last_label_x = -1e9;
  for (const Mark& m : run.planner) {
    c.line({x_of(m.t), planner_y + 2}, {x_of(m.t), planner_y + kLane - 2}, {"#111111", 1.0}, 2.0);
    if (x_of(m.t) - last_label_x > 90) {  // labels that would overlap are left to the marks
      c.text({x_of(m.t) + 4, planner_y + 15}, m.text, 10, ink);
      last_label_x = x_of(m.t);
    }
  }

  for (std::size_t i = 0; i < lanes.size(); ++i) {
    const TaskLane& lane = *lanes[i];
    const double y = kTop + kLane * static_cast<double>(i + 1);
    const Colour colour = source_colour(lane.source);
    if (i % 2 == 0) c.rect({kLabelWidth, y}, {kPlotWidth, kLane}, {"#f4f4f4", 1.0});
    c.text({kLabelWidth - 8, y + 16}, fmt::format("{} #{}", lane.label, lane.id), 12, colour, Anchor::End);
    const auto band = [&](const Interval& v, double top, double height, double opacity) {
      const double x0 = x_of(v.from);
      c.rect({x0, y + top}, {std::max(1.5, x_of(v.to) - x0), height}, {colour.hex, opacity});
    };
    band(lane.present, 3, kLane - 6, 0.18);
    for (const auto& v : lane.selected) band(v, 6, kLane - 12, 0.45);
    for (const auto& v : lane.activated) {
      c.line({x_of(v.from), y + kLane - 5}, {x_of(v.to), y + kLane - 5}, {"#555555", 1.0}, 2.0);
    }
    for (const auto& v : lane.exploited) {
      c.line({x_of(v.from), y + kLane / 2}, {std::max(x_of(v.to), x_of(v.from) + 1.0), y + kLane / 2}, ink, 3.0);
    }
  }

  // Legend: what the marks mean, and the sources' colours.
  double x = kLabelWidth;
  const double ly = bottom + 28;
  c.rect({x, ly - 10}, {24, 12}, {"#888888", 0.18});
  c.text({x + 30, ly}, "in the DTW", 12, ink);
  x += 110;
  c.rect({x, ly - 8}, {24, 8}, {"#888888", 0.45});
  c.text({x + 30, ly}, "selected", 12, ink);
  x += 95;
  c.line({x, ly - 4}, {x + 24, ly - 4}, {"#555555", 1.0}, 2.0);
  c.text({x + 30, ly}, "behavior activated", 12, ink);
  x += 160;
  c.line({x, ly - 4}, {x + 24, ly - 4}, ink, 3.0);
  c.text({x + 30, ly}, "exploited (in control)", 12, ink);
  x = kLabelWidth;
  std::set<std::string> sources;
  for (const TaskLane* l : lanes) sources.insert(l->source);
  for (const auto& source : sources) {
    c.rect({x, ly + 16}, {12, 12}, source_colour(source));
    c.text({x + 18, ly + 26}, source, 12, ink);
    x += 30 + 7.5 * static_cast<double>(source.size());
  }
  (void)size;
}

}  // namespace mba::viz
