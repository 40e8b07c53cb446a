#include "nav/particle_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <tuple>

#include "geometry/angle.hpp"

namespace mba::nav {

ParticleFilter::ParticleFilter(const OccupancyGrid& map, LocalizerOptions options, std::uint64_t seed)
    : frame_(map.width(), map.height(), map.resolution(), map.origin()), options_(options), rng_(seed) {
  if (options_.particles <= 0) throw std::invalid_argument("ParticleFilter: particles must be positive");
  if (options_.laser.beams <= 0) throw std::invalid_argument("ParticleFilter: laser beams must be positive");
  const DistanceField distances{map};
  hit_table_.resize(map.size());
  const double two_sigma_sq = 2.0 * options_.laser.sigma_hit * options_.laser.sigma_hit;
  for (std::size_t i = 0; i < map.size(); ++i) {
    const double d = distances.at(map.cell_at(i));
    hit_table_[i] = static_cast<float>(options_.laser.z_hit * std::exp(-d * d / two_sigma_sq));
    if (map.is_free(map.cell_at(i))) free_cells_.push_back(i);
  }
  if (free_cells_.empty()) throw std::invalid_argument("ParticleFilter: the map has no free cell");
}

void ParticleFilter::initialize(const Pose2& mean, double sigma_x, double sigma_y, double sigma_theta) {
  std::normal_distribution<double> nx(mean.position.x, sigma_x);
  std::normal_distribution<double> ny(mean.position.y, sigma_y);
  std::normal_distribution<double> nt(mean.theta, sigma_theta);
  particles_.assign(static_cast<std::size_t>(options_.particles), {});
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (auto& p : particles_) p = {{{nx(rng_), ny(rng_)}, normalize_angle(nt(rng_))}, w};
  last_odometry_.reset();
  first_scan_ = true;
}

Pose2 ParticleFilter::random_free_pose() {
  std::uniform_int_distribution<std::size_t> pick(0, free_cells_.size() - 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Cell c = frame_.cell_at(free_cells_[pick(rng_)]);
  const Vec2 p = frame_.to_world({c.x + unit(rng_), c.y + unit(rng_)});
  return {p, normalize_angle(unit(rng_) * 2.0 * std::numbers::pi)};
}

void ParticleFilter::initialize_global() {
  const std::size_t n = static_cast<std::size_t>(options_.kld ? options_.max_particles : options_.particles);
  particles_.assign(n, {});
  for (auto& p : particles_) p = {random_free_pose(), 1.0 / static_cast<double>(n)};
  last_odometry_.reset();
  first_scan_ = true;
}

void ParticleFilter::predict(const Pose2& previous, const Pose2& current) {
  const Pose2 delta = previous.between(current);
  const double trans = delta.position.norm();
  const double rot1 = trans < 1e-6 ? 0.0 : angle_difference(std::atan2(delta.position.y, delta.position.x), 0.0);
  const double rot2 = angle_difference(delta.theta, rot1);
  // Rotating backwards is no more rotation than forwards.
  const double r1 = std::min(std::abs(rot1), std::abs(angle_difference(rot1, std::numbers::pi)));
  const double r2 = std::min(std::abs(rot2), std::abs(angle_difference(rot2, std::numbers::pi)));
  const MotionNoise& a = options_.motion;
  const double sd_rot1 = std::sqrt(a.rot_from_rot * r1 * r1 + a.rot_from_trans * trans * trans);
  const double sd_trans = std::sqrt(a.trans_from_trans * trans * trans + a.trans_from_rot * (r1 * r1 + r2 * r2));
  const double sd_rot2 = std::sqrt(a.rot_from_rot * r2 * r2 + a.rot_from_trans * trans * trans);
  std::normal_distribution<double> unit(0.0, 1.0);
  for (auto& p : particles_) {
    const double h1 = rot1 - sd_rot1 * unit(rng_);
    const double t = trans - sd_trans * unit(rng_);
    const double h2 = rot2 - sd_rot2 * unit(rng_);
    const double heading = p.pose.theta + h1;
    p.pose.position = p.pose.position + Vec2{std::cos(heading), std::sin(heading)} * t;
    p.pose.theta = normalize_angle(heading + h2);
  }
}

double ParticleFilter::hit_likelihood(Vec2 world) const {
  const Vec2 g = frame_.to_grid(world);
  if (!(g.x >= 0.0 && g.y >= 0.0 && g.x < frame_.width() && g.y < frame_.height())) return 0.0;
  return hit_table_[frame_.index({static_cast<int>(g.x), static_cast<int>(g.y)})];
}

double ParticleFilter::weigh(const RangeScan& scan) {
  const LaserModel& m = options_.laser;
  if (scan.ranges.empty() || particles_.empty()) return 0.0;
  const double z_rand = scan.range_max > 0.0 ? m.z_rand / scan.range_max : 0.0;
  // The beams to use, with their endpoints in the robot's frame precomputed
  // as a direction; the particle's heading rotates them.
  struct Beam {
    double range;
    double cos_a;
    double sin_a;
  };
  std::vector<Beam> beams;
  const std::size_t count = scan.ranges.size();
  const std::size_t used = std::min<std::size_t>(count, static_cast<std::size_t>(m.beams));
  for (std::size_t k = 0; k < used; ++k) {
    const std::size_t i = used == 1 ? 0 : k * (count - 1) / (used - 1);
    const double r = scan.ranges[i];
    if (!(r < scan.range_max) || r <= 0.0) continue;  // max-range readings carry no position
    const double a = m.sensor.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    beams.push_back({r, std::cos(a), std::sin(a)});
  }
  double total = 0.0;
  for (auto& p : particles_) {
    const double c = std::cos(p.pose.theta);
    const double s = std::sin(p.pose.theta);
    const Vec2 sensor = p.pose.transform(m.sensor.position);
    // The likelihood-field model's beams are far from independent; AMCL's
    // sum of cubed likelihoods keeps the weights from collapsing onto a few
    // particles while still rewarding agreement.
    double weight = 1.0;
    for (const Beam& b : beams) {
      const Vec2 local{b.range * b.cos_a, b.range * b.sin_a};
      const Vec2 end{sensor.x + c * local.x - s * local.y, sensor.y + s * local.x + c * local.y};
      const double pz = hit_likelihood(end) + z_rand;
      weight += pz * pz * pz;
    }
    p.weight *= weight;
    total += p.weight;
  }
  // The prior weights sum to one, so `total` is the measurement's mean
  // likelihood, whatever the particle count: what augmented MCL compares.
  if (total > 0.0) {
    for (auto& p : particles_) p.weight /= total;
  }
  return total;
}

std::size_t ParticleFilter::kld_bound(std::size_t k) const {
  if (k <= 1) return static_cast<std::size_t>(options_.min_particles);
  const double km1 = static_cast<double>(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double b = 1.0 - a + std::sqrt(a) * options_.kld_z;
  const double n = std::ceil(km1 / (2.0 * options_.kld_error) * b * b * b);
  return static_cast<std::size_t>(
      std::clamp(n, static_cast<double>(options_.min_particles), static_cast<double>(options_.max_particles)));
}

void ParticleFilter::resample(double mean_weight) {
  if (particles_.empty()) return;
  double inject = 0.0;
  if (options_.recover && mean_weight > 0.0) {
    w_slow_ = w_slow_ == 0.0 ? mean_weight : w_slow_ + options_.alpha_slow * (mean_weight - w_slow_);
    w_fast_ = w_fast_ == 0.0 ? mean_weight : w_fast_ + options_.alpha_fast * (mean_weight - w_fast_);
    inject = std::max(0.0, 1.0 - w_fast_ / w_slow_);
  }
  std::vector<double> cumulative(particles_.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < particles_.size(); ++k) cumulative[k] = sum += particles_[k].weight;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto drawn = [&](double u) {
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u * sum);
    return particles_[std::min(static_cast<std::size_t>(it - cumulative.begin()), particles_.size() - 1)].pose;
  };
  const auto draw = [&](double u) -> Particle {
    if (inject > 0.0 && unit(rng_) < inject) return {random_free_pose(), 1.0};
    return {drawn(u), 1.0};
  };

  std::vector<Particle> next;
  if (!options_.kld) {
    // Low-variance (systematic) resampling: one random offset, evenly
    // spaced pointers through the cumulative weights.
    const auto target = static_cast<std::size_t>(options_.particles);
    next.reserve(target);
    const double offset = unit(rng_);
    for (std::size_t k = 0; k < target; ++k) next.push_back(draw((static_cast<double>(k) + offset) / target));
  } else {
    // KLD sampling does not know the count in advance: independent draws
    // until the count bounds the error for the bins the samples occupy.
    std::set<std::tuple<int, int, int>> bins;
    while (next.size() < static_cast<std::size_t>(options_.max_particles)) {
      next.push_back(draw(unit(rng_)));
      const Pose2& p = next.back().pose;
      bins.emplace(static_cast<int>(std::floor(p.position.x / 0.5)), static_cast<int>(std::floor(p.position.y / 0.5)),
                   static_cast<int>(std::floor(p.theta / deg_to_rad(10.0))));
      if (next.size() >= kld_bound(bins.size())) break;
    }
  }
  const double w = 1.0 / static_cast<double>(next.size());
  for (auto& p : next) p.weight = w;
  particles_ = std::move(next);
}

bool ParticleFilter::update(const Pose2& odometry, const RangeScan& scan) {
  if (last_odometry_) {
    const Pose2 moved = last_odometry_->between(odometry);
    const bool enough =
        moved.position.norm() >= options_.update_distance || std::abs(moved.theta) >= options_.update_angle;
    if (!enough && !first_scan_) return false;
    predict(*last_odometry_, odometry);
  }
  last_odometry_ = odometry;
  first_scan_ = false;
  resample(weigh(scan));
  return true;
}

LocalizationEstimate ParticleFilter::estimate() const {
  LocalizationEstimate e;
  double total = 0.0;
  double sx = 0.0;
  double sy = 0.0;
  double sc = 0.0;
  double ss = 0.0;
  for (const auto& p : particles_) {
    total += p.weight;
    sx += p.weight * p.pose.position.x;
    sy += p.weight * p.pose.position.y;
    sc += p.weight * std::cos(p.pose.theta);
    ss += p.weight * std::sin(p.pose.theta);
  }
  if (total <= 0.0) return e;
  e.pose = {{sx / total, sy / total}, std::atan2(ss, sc)};
  for (const auto& p : particles_) {
    const std::array<double, 3> d{p.pose.position.x - e.pose.position.x, p.pose.position.y - e.pose.position.y,
                                  angle_difference(p.pose.theta, e.pose.theta)};
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) e.covariance[r * 3 + c] += p.weight * d[r] * d[c] / total;
    }
  }
  return e;
}

}  // namespace mba::nav
