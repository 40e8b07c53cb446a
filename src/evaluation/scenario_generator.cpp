#include "evaluation/scenario_generator.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "evaluation/guard_oracle.hpp"
#include "evaluation/seeded_random.hpp"
#include "io/file_error.hpp"

namespace mba::evaluation {

namespace {

using Seconds = std::int64_t;  // whole seconds: the file's times are exact

constexpr double kLeadSpeedFactor = 0.8;  // a late request still leaves time to cross at this share of top speed
constexpr Seconds kLeadMargin = 30;       // and this much more
constexpr Seconds kRequestWindow = 600;   // every request in the first ten minutes
constexpr Seconds kMinGuard = 60;
constexpr Seconds kMaxGuard = 300;
constexpr double kSlackSpeed = 0.3;  // m/s: the duration lets the deliveries be done this slowly
constexpr double kMessageSeconds = 5.0;
constexpr Seconds kEndMargin = 60;
constexpr Seconds kMaxDuration = 60 * 60;

struct DraftGuard {
  GeneratedGuard about;
  std::string area;
  Seconds start = 0;
  Seconds duration = 0;
  Seconds requested = 0;
  [[nodiscard]] Seconds end() const { return start + duration; }
};

struct DraftDelivery {
  std::string id;
  std::string from;
  std::string to;
  Seconds requested = 0;
};

class Generator {
 public:
  Generator(const PlaceDistances& map, const GeneratorOptions& options)
      : map_(map), options_(options), random_(options.seed) {
    lead_ = static_cast<Seconds>(std::ceil(map.diameter() / (kLeadSpeedFactor * options.max_speed))) + kLeadMargin;
  }

  GeneratedScenario generate() {
    GeneratedScenario s;
    s.name = options_.name.empty() ? fmt::format("eval-{:04}", options_.seed) : options_.name;
    s.seed = options_.seed;
    s.max_speed = options_.max_speed;
    s.start = any_waypoint();
    const auto guard_count = random_.integer(1, 4);
    const auto delivery_count = random_.integer(2, 8);
    // A third of the scenarios have only Guards that can all be kept.
    const bool all_keepable = random_.chance(1.0 / 3.0);
    for (std::int64_t i = 0; i < guard_count; ++i) add_guard(all_keepable);
    for (std::int64_t i = 0; i < delivery_count; ++i) add_delivery();

    const GuardBound bound = guards_upper_bound(oracle_guards(), travel(), options_.max_speed);
    s.keepable_guards = bound.keepable;
    // Every task must be possible: drop the last deliveries while they would
    // not fit in the longest run allowed.
    Seconds duration = duration_for(bound);
    while (duration > kMaxDuration && deliveries_.size() > 2) {
      deliveries_.pop_back();
      duration = duration_for(bound);
    }
    s.duration = at_seconds(static_cast<double>(std::min(duration, kMaxDuration)));
    for (const auto& g : guards_) {
      s.guards.push_back(g.about);
      s.requests.push_back({at_seconds(static_cast<double>(g.requested)), g.about.id,
                            GuardRequest{g.area, at_seconds(static_cast<double>(g.start)),
                                         seconds(static_cast<double>(g.duration)), std::nullopt}});
    }
    for (const auto& d : deliveries_) {
      s.requests.push_back(
          {at_seconds(static_cast<double>(d.requested)), d.id, DeliverRequest{d.from, d.to, std::nullopt}});
    }
    // Stable, so that requests made at the same second keep one order.
    std::stable_sort(s.requests.begin(), s.requests.end(), [](const auto& a, const auto& b) { return a.at < b.at; });
    return s;
  }

 private:
  std::string any_waypoint() { return map_.waypoints()[random_.index(map_.waypoints().size())]; }

  std::string waypoint_other_than(const std::string& name) {
    std::vector<std::string> others;
    for (const auto& w : map_.waypoints())
      if (w != name) others.push_back(w);
    return others[random_.index(others.size())];
  }

  double metres(const std::string& from, const std::string& to) const { return map_.metres(from, to).value_or(0.0); }

  TravelMetres travel() const {
    return [this](const std::string& a, const std::string& b) { return map_.metres(a, b); };
  }

  // Picks by weight: the index of the chosen weight.
  std::size_t weighted(const std::vector<int>& weights) {
    int total = 0;
    for (int w : weights) total += w;
    auto draw = random_.integer(0, total - 1);
    for (std::size_t i = 0; i < weights.size(); ++i) {
      if (draw < weights[i]) return i;
      draw -= weights[i];
    }
    return weights.size() - 1;
  }

  void add_guard(bool all_keepable) {
    DraftGuard g;
    g.about.id = fmt::format("guard{}", guards_.size() + 1);
    g.duration = random_.integer(kMinGuard, kMaxGuard);
    if (guards_.empty()) {
      g.about.relation = GuardRelation::First;
      g.area = any_waypoint();
      g.start = random_.integer(lead_ + 20, lead_ + 480);
    } else {
      // Mostly after the last Guard, which makes chains; sometimes after an
      // earlier one.
      const DraftGuard& p = random_.chance(0.75) ? guards_.back() : guards_[random_.index(guards_.size())];
      static constexpr GuardRelation kRelations[] = {GuardRelation::Keepable, GuardRelation::ClashByOverlap,
                                                     GuardRelation::ClashByTravel, GuardRelation::SameAreaOverlap,
                                                     GuardRelation::Independent};
      const std::vector<int> weights = all_keepable ? std::vector<int>{4, 0, 0, 1, 0} : std::vector<int>{4, 2, 2, 1, 1};
      g.about.relation = kRelations[weighted(weights)];
      g.about.after = p.about.id;
      switch (g.about.relation) {
        case GuardRelation::Keepable: {
          g.area = waypoint_other_than(p.area);
          const double d = metres(p.area, g.area);
          g.start = p.end() + static_cast<Seconds>(std::ceil(d / (kLeadSpeedFactor * options_.max_speed))) +
                    random_.integer(20, 120);
          break;
        }
        case GuardRelation::ClashByOverlap:
          g.area = waypoint_other_than(p.area);
          g.start = random_.integer(p.start, p.end() - 10);
          break;
        case GuardRelation::ClashByTravel: {
          g.area = far_from(p.area);
          const double d = metres(p.area, g.area);
          // Less than the trip takes at top speed: after keeping p, no robot makes it.
          g.start = p.end() + static_cast<Seconds>(std::floor(d / options_.max_speed * random_.real(0.15, 0.75)));
          break;
        }
        case GuardRelation::SameAreaOverlap:
          g.area = p.area;
          g.start = random_.integer(p.start, p.end() - 10);
          break;
        case GuardRelation::Independent:
        case GuardRelation::First:
          g.about.after.clear();
          g.area = any_waypoint();
          g.start = random_.integer(lead_ + 20, lead_ + 900);
          break;
      }
    }
    // The request: in the first ten minutes, never less than the lead
    // before the start; a late one only just so.
    const Seconds earliest_lead = std::max(lead_, g.start - kRequestWindow);
    Seconds lead = 0;
    if (random_.chance(0.3)) {
      lead = std::max(earliest_lead, lead_ + random_.integer(0, 20));
    } else {
      lead = random_.integer(earliest_lead, std::max(earliest_lead, std::min(g.start, lead_ + 480)));
    }
    g.about.late = lead <= lead_ + 20;
    g.requested = g.start - lead;
    guards_.push_back(std::move(g));
  }

  // A waypoint at least 10 m away when there is one, else the farthest.
  std::string far_from(const std::string& area) {
    std::vector<std::string> far;
    std::string farthest = waypoint_other_than(area);
    for (const auto& w : map_.waypoints()) {
      if (w == area) continue;
      if (metres(area, w) >= 10.0) far.push_back(w);
      if (metres(area, w) > metres(area, farthest)) farthest = w;
    }
    return far.empty() ? farthest : far[random_.index(far.size())];
  }

  void add_delivery() {
    DraftDelivery d;
    d.id = fmt::format("msg{}", deliveries_.size() + 1);
    d.from = any_waypoint();
    d.to = waypoint_other_than(d.from);
    Seconds first_start = kRequestWindow;
    for (const auto& g : guards_) first_start = std::min(first_start, g.start);
    // The gaps between the Guards' periods that begin in the request window.
    std::vector<std::pair<Seconds, Seconds>> gaps;
    std::vector<const DraftGuard*> by_start;
    for (const auto& g : guards_) by_start.push_back(&g);
    std::stable_sort(by_start.begin(), by_start.end(), [](auto* a, auto* b) { return a->start < b->start; });
    Seconds busy_until = 0;
    for (const DraftGuard* g : by_start) {
      if (busy_until > 0 && g->start > busy_until && busy_until < kRequestWindow)
        gaps.emplace_back(busy_until, std::min(g->start, kRequestWindow));
      busy_until = std::max(busy_until, g->end());
    }
    switch (random_.integer(0, 2)) {
      case 0:  // before the first Guard begins
        d.requested = random_.integer(0, std::max<Seconds>(0, first_start - 1));
        break;
      case 1:  // between two Guards, or during one when none leaves a gap in time
        if (!gaps.empty()) {
          const auto& gap = gaps[random_.index(gaps.size())];
          d.requested = random_.integer(gap.first, gap.second);
        } else {
          d.requested = random_.integer(std::min(first_start, kRequestWindow), kRequestWindow);
        }
        break;
      default: d.requested = random_.integer(0, kRequestWindow); break;
    }
    deliveries_.push_back(std::move(d));
  }

  std::vector<OracleGuard> oracle_guards() const {
    std::vector<OracleGuard> list;
    for (const auto& g : guards_) {
      list.push_back({g.about.id, g.area, static_cast<double>(g.requested), static_cast<double>(g.start),
                      static_cast<double>(g.duration)});
    }
    return list;
  }

  // Long enough for every task: keep the oracle's chain of Guards, then,
  // after the last Guard ends, do the deliveries one by one in the order
  // asked, at kSlackSpeed; and a minute more.
  Seconds duration_for(const GuardBound& bound) const {
    double t = 0.0;
    for (const auto& g : guards_) t = std::max(t, static_cast<double>(g.end()));
    std::string at = area_after_chain(bound);
    std::vector<const DraftDelivery*> in_order;
    for (const auto& d : deliveries_) in_order.push_back(&d);
    std::stable_sort(in_order.begin(), in_order.end(), [](auto* a, auto* b) { return a->requested < b->requested; });
    std::vector<OracleDelivery> oracle;
    for (const DraftDelivery* d : in_order) {
      t = std::max(t, static_cast<double>(d->requested)) +
          (metres(at, d->from) + metres(d->from, d->to)) / kSlackSpeed + 2.0 * kMessageSeconds;
      at = d->to;
      oracle.push_back({d->id, d->from, d->to, static_cast<double>(d->requested)});
    }
    t = std::max(t, deliveries_lower_bound_s(oracle, travel(), options_.max_speed, kMessageSeconds));
    return static_cast<Seconds>(std::ceil(t)) + kEndMargin;
  }

  // Where the robot is after the oracle's chain: the last Guard's area.
  std::string area_after_chain(const GuardBound& bound) const {
    for (const auto& g : guards_)
      if (!bound.chain.empty() && g.about.id == bound.chain.back()) return g.area;
    return guards_.empty() ? map_.waypoints().front() : guards_.back().area;
  }

  const PlaceDistances& map_;
  GeneratorOptions options_;
  SeededRandom random_;
  Seconds lead_ = 0;
  std::vector<DraftGuard> guards_;
  std::vector<DraftDelivery> deliveries_;
};

}  // namespace

const char* to_string(GuardRelation relation) {
  switch (relation) {
    case GuardRelation::First: return "the first";
    case GuardRelation::Keepable: return "keepable after";
    case GuardRelation::ClashByOverlap: return "clashes (overlapping, elsewhere) with";
    case GuardRelation::ClashByTravel: return "clashes (too far to reach in time) with";
    case GuardRelation::SameAreaOverlap: return "overlaps at the same area with";
    case GuardRelation::Independent: return "independent";
  }
  return "?";
}

GeneratedScenario generate_scenario(const PlaceDistances& map, const GeneratorOptions& options) {
  return Generator{map, options}.generate();
}

std::string scenario_yaml(const GeneratedScenario& s, const std::string& waypoints_ref) {
  int guards = 0;
  int deliveries = 0;
  for (const auto& r : s.requests) {
    guards += std::holds_alternative<GuardRequest>(r.what) ? 1 : 0;
    deliveries += std::holds_alternative<DeliverRequest>(r.what) ? 1 : 0;
  }
  std::string out = fmt::format(
      "# Generated for the decision-quality evaluation (docs/EVALUATION.md) from\n"
      "# seed {}: {} Guard{} (the oracle keeps at most {} on time), {} deliveries.\n",
      s.seed, guards, guards == 1 ? "" : "s", s.keepable_guards, deliveries);
  for (const auto& g : s.guards) {
    out += fmt::format("#   {}: {}{}{}\n", g.id, to_string(g.relation), g.after.empty() ? "" : " " + g.after,
                       g.late ? ", requested late" : "");
  }
  out += fmt::format("name: {}\n", s.name);
  // Quoted, so that any path reads back as written.
  std::string quoted;
  for (const char c : waypoints_ref) quoted += c == '"' || c == '\\' ? std::string{'\\', c} : std::string{c};
  out += fmt::format("waypoints: \"{}\"\n", quoted);
  out += fmt::format("seed: {}\n", s.seed);
  out += fmt::format("duration: \"{}\"\n", format_mm_ss(s.duration));
  out += "end_when_idle: true\n";
  out += fmt::format("robot: {{start: {}, max_speed: {}}}\n", s.start, s.max_speed);
  out += "requests:\n";
  for (const auto& r : s.requests) {
    const std::string at = format_mm_ss(r.at);
    if (const auto* g = std::get_if<GuardRequest>(&r.what)) {
      out += fmt::format("  - {{at: \"{}\", id: {}, guard: {{area: {}, start: \"{}\", duration: {}}}}}\n", at, r.id,
                         g->area, format_mm_ss(g->start), std::llround(to_seconds(g->duration)));
    } else if (const auto* d = std::get_if<DeliverRequest>(&r.what)) {
      out += fmt::format("  - {{at: \"{}\", id: {}, deliver: {{from: {}, to: {}}}}}\n", at, r.id, d->from, d->to);
    }
  }
  return out;
}

std::filesystem::path write_scenario(const GeneratedScenario& scenario, const PlaceDistances& map,
                                     const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const auto dir = std::filesystem::absolute(folder).lexically_normal();
  const auto waypoints = std::filesystem::absolute(map.file()).lexically_normal();
  // Relative when the two share a folder below the root (a repository's
  // maps from its runs), so that the tree can move; absolute otherwise.
  const auto top = [](const std::filesystem::path& p) {
    return std::next(p.begin()) == p.end() ? p : *std::next(p.begin());
  };
  auto ref = top(dir) == top(waypoints) ? waypoints.lexically_relative(dir) : waypoints;
  if (ref.empty()) ref = waypoints;
  const auto file = folder / (scenario.name + ".yaml");
  std::ofstream out(file, std::ios::binary);
  out << scenario_yaml(scenario, ref.generic_string());
  if (!out) throw FileError(file, "cannot write the scenario");
  return file;
}

}  // namespace mba::evaluation
