#include "evaluation/scenario_generator.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "application/paper_application.hpp"
#include "evaluation/guard_oracle.hpp"
#include "evaluation/seeded_random.hpp"
#include "io/file_error.hpp"

namespace mba::evaluation {

namespace {

using Seconds = std::int64_t;  // whole seconds: the file's times are exact

constexpr double kLeadSpeedFactor = 0.8;  // a late request still leaves time to cross at this share of top speed
constexpr Seconds kLeadMargin = 30;       // and this much more
constexpr Seconds kRequestWindow = 600;   // every request in the first ten minutes
constexpr Seconds kDayWindow = 3600;      // a day-scale scenario's: an hour
constexpr Seconds kMaxDayDuration = 8 * 60 * 60;  // a cap: the run ends when the work is done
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
    if (options.family == Family::DayScale) {
      window_ = kDayWindow;
      max_duration_ = kMaxDayDuration;
    }
  }

  GeneratedScenario generate() {
    GeneratedScenario s;
    s.name = options_.name.empty() ? fmt::format("eval-{:04}", options_.seed) : options_.name;
    s.seed = options_.seed;
    s.max_speed = options_.max_speed;
    s.family = options_.family;
    s.start = any_waypoint();
    make_tasks();

    const GuardBound bound = guards_upper_bound(oracle_guards(), travel(), options_.max_speed);
    s.keepable_guards = bound.keepable;
    // Every task must be possible: drop the last deliveries while they would
    // not fit in the longest run allowed.
    Seconds duration = duration_for(bound);
    while (duration > max_duration_ && deliveries_.size() > 2) {
      deliveries_.pop_back();
      duration = duration_for(bound);
    }
    s.duration = at_seconds(static_cast<double>(std::min(duration, max_duration_)));
    for (const auto& g : guards_) {
      s.guards.push_back(g.about);
      s.requests.push_back(
          {at_seconds(static_cast<double>(g.requested)), g.about.id,
           guard_request(g.area, at_seconds(static_cast<double>(g.start)), seconds(static_cast<double>(g.duration)))});
    }
    for (const auto& d : deliveries_) {
      s.requests.push_back({at_seconds(static_cast<double>(d.requested)), d.id, delivery_request(d.from, d.to)});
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

  // The Guards and deliveries of the family. Weights are for the relations
  // of each Guard after the first to an earlier one: keepable after it,
  // clashing by overlap, clashing by travel, at the same area, independent.
  void make_tasks() {
    switch (options_.family) {
      case Family::Mixed: {
        const auto guard_count = random_.integer(1, 4);
        const auto delivery_count = random_.integer(2, 8);
        // A third of the scenarios have only Guards that can all be kept.
        const bool all_keepable = random_.chance(1.0 / 3.0);
        const std::vector<int> w = all_keepable ? std::vector<int>{4, 0, 0, 1, 0} : std::vector<int>{4, 2, 2, 1, 1};
        for (std::int64_t i = 0; i < guard_count; ++i) add_guard(w);
        for (std::int64_t i = 0; i < delivery_count; ++i) add_delivery();
        break;
      }
      case Family::OverlapElsewhere: guards_and_deliveries(2, 4, {1, 4, 0, 0, 0}); break;
      case Family::OverlapSamePlace: guards_and_deliveries(3, 4, {1, 1, 0, 3, 0}); break;
      case Family::ShortGaps:
        short_gaps_ = true;
        guards_and_deliveries(2, 4, {2, 0, 3, 0, 0});
        break;
      case Family::ShortNotice:
        short_notice_ = true;
        guards_and_deliveries(1, 4, {4, 2, 2, 1, 1});
        break;
      case Family::ComesBack: comes_back(); break;
      case Family::DeliveriesBeforeGuard:
        guards_and_deliveries(1, 4, {4, 2, 2, 1, 1});
        for (auto& d : deliveries_) {
          const DraftGuard& g = guards_[random_.index(guards_.size())];
          // Just before it begins, be that after the request window.
          d.requested = std::max<Seconds>(0, g.start - random_.integer(10, 60));
        }
        break;
      case Family::Burst:
        guards_and_deliveries(2, 4, {4, 2, 2, 1, 1});
        in_bursts();
        break;
      case Family::ChallengeDay:  // made by challenge_day_generator: the paper's tasks only here
      case Family::DayScale: {
        const auto guard_count = random_.integer(8, 10);
        for (std::int64_t i = 0; i < guard_count; ++i) add_guard({4, 1, 1, 1, 2});
        const auto delivery_count = random_.integer(40, 60);
        for (std::int64_t i = 0; i < delivery_count; ++i) add_delivery();
        break;
      }
    }
  }

  void guards_and_deliveries(std::int64_t fewest, std::int64_t most, const std::vector<int>& weights) {
    const auto guard_count = random_.integer(fewest, most);
    for (std::int64_t i = 0; i < guard_count; ++i) add_guard(weights);
    const auto delivery_count = random_.integer(2, 8);
    for (std::int64_t i = 0; i < delivery_count; ++i) add_delivery();
  }

  // g1, a long Guard; g2 clashing with it by overlap, elsewhere, requested
  // just after it; then, minutes later, g3, which clashes with g1 too but
  // can be kept after g2: two Guards, g2 and g3, can be kept, but only by
  // taking up again the one set aside for g1.
  void comes_back() {
    DraftGuard g1;
    g1.about = {"guard1", GuardRelation::First, "", false};
    g1.area = any_waypoint();
    g1.start = random_.integer(lead_ + 120, lead_ + 300);
    g1.duration = random_.integer(240, 300);
    g1.requested = std::max<Seconds>(0, g1.start - lead_ - random_.integer(60, 200));
    DraftGuard g2;
    g2.about = {"guard2", GuardRelation::ClashByOverlap, "guard1", false};
    g2.area = waypoint_other_than(g1.area);
    g2.start = g1.start + random_.integer(10, 60);
    g2.duration = random_.integer(60, 90);
    g2.requested = g1.requested + random_.integer(5, 30);
    DraftGuard g3;
    g3.about = {"guard3", GuardRelation::Keepable, "guard2", false};
    g3.area = waypoint_other_than(g1.area);
    const double d = metres(g2.area, g3.area);
    g3.start = g2.end() + static_cast<Seconds>(std::ceil(d / (kLeadSpeedFactor * options_.max_speed))) +
               random_.integer(20, 60);
    g3.duration = random_.integer(60, 120);
    // g1 still under way when g3 begins: they clash.
    g1.duration = std::max(g1.duration, g3.start - g1.start + random_.integer(20, 60));
    g3.requested = std::max(g2.requested + random_.integer(60, 240), g3.start - lead_ - random_.integer(0, 60));
    g3.requested = std::min(g3.requested, g3.start - lead_);
    for (DraftGuard* g : {&g1, &g2, &g3}) guards_.push_back(std::move(*g));
    const auto delivery_count = random_.integer(2, 6);
    for (std::int64_t i = 0; i < delivery_count; ++i) add_delivery();
  }

  // Every request at one instant or two, each no later than a Guard's
  // start less the lead (so that its first Guard can still be reached).
  void in_bursts() {
    Seconds first = random_.integer(0, 120);
    for (const auto& g : guards_) first = std::min(first, std::max<Seconds>(0, g.start - lead_));
    const Seconds second = first + random_.integer(120, 360);
    const bool two = random_.chance(0.5);
    for (auto& g : guards_) g.requested = two && random_.chance(0.5) && g.start - second >= lead_ ? second : first;
    for (auto& d : deliveries_) d.requested = two && random_.chance(0.5) ? second : first;
  }

  void add_guard(const std::vector<int>& weights) {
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
      g.about.relation = kRelations[weighted(weights)];
      g.about.after = p.about.id;
      switch (g.about.relation) {
        case GuardRelation::Keepable: {
          g.area = waypoint_other_than(p.area);
          const double d = metres(p.area, g.area);
          if (short_gaps_) {
            // Only just long enough: the trip at 0.8 to 1 times the top speed, and 5-20 s.
            g.start = p.end() + static_cast<Seconds>(std::ceil(d / options_.max_speed * random_.real(1.0, 1.25))) +
                      random_.integer(5, 20);
          } else {
            g.start = p.end() + static_cast<Seconds>(std::ceil(d / (kLeadSpeedFactor * options_.max_speed))) +
                      random_.integer(20, 120);
          }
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
          g.start = random_.integer(lead_ + 20, lead_ + std::max<Seconds>(900, window_));
          break;
      }
    }
    // The request: in the request window, never less than the lead before
    // the start; a late one only just so. At short notice: 30-100 s before.
    const Seconds earliest_lead = std::max(lead_, g.start - window_);
    Seconds lead = 0;
    if (short_notice_) {
      lead = std::min(g.start, random_.integer(30, 100));
    } else if (random_.chance(0.3)) {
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
    Seconds first_start = window_;
    for (const auto& g : guards_) first_start = std::min(first_start, g.start);
    // The gaps between the Guards' periods that begin in the request window.
    std::vector<std::pair<Seconds, Seconds>> gaps;
    std::vector<const DraftGuard*> by_start;
    for (const auto& g : guards_) by_start.push_back(&g);
    std::stable_sort(by_start.begin(), by_start.end(), [](auto* a, auto* b) { return a->start < b->start; });
    Seconds busy_until = 0;
    for (const DraftGuard* g : by_start) {
      if (busy_until > 0 && g->start > busy_until && busy_until < window_)
        gaps.emplace_back(busy_until, std::min(g->start, window_));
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
          d.requested = random_.integer(std::min(first_start, window_), window_);
        }
        break;
      default: d.requested = random_.integer(0, window_); break;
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
  Seconds window_ = kRequestWindow;
  Seconds max_duration_ = kMaxDuration;
  bool short_gaps_ = false;
  bool short_notice_ = false;
  std::vector<DraftGuard> guards_;
  std::vector<DraftDelivery> deliveries_;
};

}  // namespace

const char* to_string(Family family) {
  switch (family) {
    case Family::Mixed: return "mixed";
    case Family::OverlapElsewhere: return "overlap-elsewhere";
    case Family::OverlapSamePlace: return "overlap-same-place";
    case Family::ShortGaps: return "short-gaps";
    case Family::ShortNotice: return "short-notice";
    case Family::ComesBack: return "comes-back";
    case Family::DeliveriesBeforeGuard: return "deliveries-before-guard";
    case Family::Burst: return "burst";
    case Family::DayScale: return "day-scale";
    case Family::ChallengeDay: return "challenge-day";
  }
  return "?";
}

std::vector<Family> all_families() {
  return {Family::Mixed,       Family::OverlapElsewhere, Family::OverlapSamePlace,      Family::ShortGaps,
          Family::ShortNotice, Family::ComesBack,        Family::DeliveriesBeforeGuard, Family::Burst,
          Family::DayScale,    Family::ChallengeDay};
}

std::optional<Family> family_named(std::string_view name) {
  for (const Family f : all_families())
    if (name == to_string(f)) return f;
  return std::nullopt;
}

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

namespace {

std::string_view type_of(const UserRequest& r) {
  const auto* t = std::get_if<TaskRequest>(&r.what);
  return t != nullptr ? std::string_view{t->type} : std::string_view{};
}

}  // namespace

std::string scenario_yaml(const GeneratedScenario& s, const std::string& waypoints_ref) {
  int guards = 0;
  int deliveries = 0;
  for (const auto& r : s.requests) {
    guards += type_of(r) == app::kGuardType ? 1 : 0;
    deliveries += type_of(r) == app::kDeliveryType ? 1 : 0;
  }
  std::string out = fmt::format(
      "# Generated for the decision-quality evaluation (docs/EVALUATION.md) from\n"
      "# seed {}, family {}: {} Guard{} (the oracle keeps at most {} on time), {} deliveries.\n",
      s.seed, to_string(s.family), guards, guards == 1 ? "" : "s", s.keepable_guards, deliveries);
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
    const auto* t = std::get_if<TaskRequest>(&r.what);
    if (t == nullptr) continue;
    const auto place = [&](const char* name) { return t->params.get<WaypointRef>(name)->name; };
    if (t->type == app::kGuardType) {
      out += fmt::format("  - {{at: \"{}\", id: {}, guard: {{area: {}, start: \"{}\", duration: {}}}}}\n", at, r.id,
                         place("area"), format_mm_ss(*t->params.get<TimePoint>("start")),
                         std::llround(to_seconds(*t->params.get<Duration>("duration"))));
    } else if (t->type == app::kDeliveryType) {
      out += fmt::format("  - {{at: \"{}\", id: {}, deliver: {{from: {}, to: {}}}}}\n", at, r.id, place("from"),
                         place("to"));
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
