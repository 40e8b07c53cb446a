#include "evaluation/challenge_day_generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <utility>
#include <vector>

#include "evaluation/seeded_random.hpp"
#include "geometry/mission_time.hpp"
#include "io/file_error.hpp"

namespace mba::evaluation {
namespace {

using Seconds = std::int64_t;

constexpr Seconds kRequestWindow = 15 * 60;
constexpr double kLeadSpeedFactor = 0.8;
constexpr Seconds kLeadMargin = 30;

std::string mm_ss(Seconds s) { return format_mm_ss(at_seconds(static_cast<double>(s))); }

std::string quoted(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '"' || c == '\\' ? std::string{'\\', c} : std::string{c};
  return "\"" + out + "\"";
}

}  // namespace

std::string challenge_day_yaml(const PlaceDistances& conference, const ChallengeDayOptions& o,
                               const std::string& waypoints_ref, const std::string& application_ref) {
  SeededRandom random(o.seed);
  const auto& places = conference.waypoints();
  const auto any = [&] { return places[random.index(places.size())]; };
  const auto other_than = [&](const std::string& p) {
    for (;;)
      if (std::string q = any(); q != p) return q;
  };
  const Seconds lead =
      static_cast<Seconds>(std::ceil(conference.diameter() / (kLeadSpeedFactor * o.max_speed))) + kLeadMargin;
  // Requested no later than `lead` before `start`, within the window.
  const auto requested_before = [&](Seconds start) {
    const Seconds latest = std::max<Seconds>(0, std::min(kRequestWindow, start - lead));
    return random.integer(0, latest);
  };
  const double battery = std::round(random.real(0.33, 1.0) * 100.0) / 100.0;
  std::vector<std::pair<Seconds, std::string>> requests;
  const auto add = [&](Seconds at, std::string line) { requests.emplace_back(at, std::move(line)); };
  const Seconds opens = random.integer(60, 360);
  const Seconds closes = opens + random.integer(600, 1500);
  add(random.integer(0, 60),
      fmt::format("id: register, type: Register, params: {{desk: desk, opens: \"{}\", closes: \"{}\"}}", mm_ss(opens),
                  mm_ss(closes)));
  static const char* const kRooms[] = {"room_a", "room_b", "room_c"};
  const Seconds talk = random.integer(480, 1320);
  add(requested_before(talk),
      fmt::format("id: talk, type: Give-Talk, params: {{room: {}, start: \"{}\", duration: {}}}",
                  kRooms[random.index(3)], mm_ss(talk), random.integer(120, 300)));
  const auto guards = random.integer(1, 2);
  for (std::int64_t i = 1; i <= guards; ++i) {
    const Seconds start = random.integer(300, 2100);
    add(requested_before(start), fmt::format("id: guard{}, guard: {{area: {}, start: \"{}\", duration: {}}}", i, any(),
                                             mm_ss(start), random.integer(60, 180)));
  }
  const auto messages = random.integer(3, 6);
  for (std::int64_t i = 1; i <= messages; ++i) {
    const std::string from = any();
    add(random.integer(0, kRequestWindow),
        fmt::format("id: msg{}, deliver: {{from: {}, to: {}}}", i, from, other_than(from)));
  }
  std::string out = fmt::format(
      "# Generated for the decision-quality evaluation (docs/EVALUATION.md) from\n"
      "# seed {}, family challenge-day: a random AAAI Challenge day, the battery at {:.0f} %.\n",
      o.seed, 100.0 * battery);
  out += fmt::format("name: eval-{:04}\n", o.seed);
  out += fmt::format("application: {}\n", quoted(application_ref));
  out += fmt::format("waypoints: {}\n", quoted(waypoints_ref));
  out += fmt::format("seed: {}\n", o.seed);
  out += "duration: \"60:00\"\n";
  out += "end_when_idle: true\n";
  out += fmt::format(
      "robot: {{start: {}, max_speed: {}, battery: {}, battery_wh: 2, standing_w: 0.3, driving_w: 24, charging_w: "
      "40}}\n",
      any(), o.max_speed, battery);
  // In time order, as Obey takes them (stable for equal times).
  std::ranges::stable_sort(requests, {}, &std::pair<Seconds, std::string>::first);
  out += "requests:\n";
  for (const auto& [at, line] : requests) out += fmt::format("  - {{at: \"{}\", {}}}\n", mm_ss(at), line);
  return out;
}

std::filesystem::path write_challenge_day(const PlaceDistances& conference, const ChallengeDayOptions& o,
                                          const std::filesystem::path& folder) {
  std::filesystem::create_directories(folder);
  const auto file = folder / fmt::format("eval-{:04}.yaml", o.seed);
  std::ofstream out(file, std::ios::binary);
  out << challenge_day_yaml(conference, o,
                            std::filesystem::absolute(conference.file()).lexically_normal().generic_string(),
                            std::filesystem::absolute(o.application).lexically_normal().generic_string());
  if (!out) throw FileError(file, "cannot write the scenario");
  return file;
}

}  // namespace mba::evaluation
