#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "nav/distance_field.hpp"
#include "nav/range_scan.hpp"

namespace mba::nav {

// Noise of the odometry motion model (Thrun, Burgard and Fox, ch. 5.4): how
// much rotation and translation spread, from rotation and translation.
struct MotionNoise {
  double rot_from_rot = 0.05;
  double rot_from_trans = 0.02;
  double trans_from_trans = 0.05;
  double trans_from_rot = 0.01;
};

// The likelihood-field laser model (ch. 6.4).
struct LaserModel {
  double z_hit = 0.9;
  double z_rand = 0.1;
  double sigma_hit = 0.1;  // metres
  int beams = 60;          // beams used from each scan, evenly spread
  Pose2 sensor;            // where the sensor sits on the robot
};

struct LocalizerOptions {
  int particles = 1000;
  // KLD sampling (Fox 2003): adapt the count to how spread the belief is.
  bool kld = false;
  int min_particles = 100;
  int max_particles = 5000;
  double kld_error = 0.05;
  double kld_z = 2.33;  // upper quantile for 0.99
  // Augmented MCL (ch. 8.3.5): inject random particles when the measurement
  // likelihood falls, to recover from a kidnapping. Off when tracking.
  bool recover = false;
  double alpha_slow = 0.001;
  double alpha_fast = 0.1;
  // Update only after the robot has moved this much (no depletion at rest).
  double update_distance = 0.05;
  double update_angle = 0.05;
  MotionNoise motion;
  LaserModel laser;
};

struct Particle {
  Pose2 pose;
  double weight = 1.0;
};

struct LocalizationEstimate {
  Pose2 pose;
  std::array<double, 9> covariance{};  // row-major over (x, y, theta)
};

// Monte Carlo localization on an occupancy grid: an odometry motion model,
// a likelihood-field laser model, low-variance resampling, optional KLD
// sampling and random injection. Deterministic for a seed.
class ParticleFilter {
 public:
  ParticleFilter(const OccupancyGrid& map, LocalizerOptions options, std::uint64_t seed);

  // A Gaussian cloud around `mean` with standard deviations (m, m, rad).
  void initialize(const Pose2& mean, double sigma_x, double sigma_y, double sigma_theta);
  // A uniform spread over the free cells: the robot could be anywhere.
  void initialize_global();

  // The robot's odometry now, and a scan taken here. The filter moves its
  // particles by the odometry's change since its last update, and updates
  // only once the robot has moved enough (the first scan after
  // initialization always counts). Returns whether it updated.
  bool update(const Pose2& odometry, const RangeScan& scan);

  [[nodiscard]] LocalizationEstimate estimate() const;
  [[nodiscard]] const std::vector<Particle>& particles() const { return particles_; }
  [[nodiscard]] const LocalizerOptions& options() const { return options_; }

  // The stages of update(), for tests and benchmarks.
  void predict(const Pose2& previous_odometry, const Pose2& current_odometry);
  // Returns the scan's mean likelihood over the particles (prior-weighted).
  double weigh(const RangeScan& scan);
  void resample(double mean_weight);

 private:
  [[nodiscard]] Pose2 random_free_pose();
  [[nodiscard]] double hit_likelihood(Vec2 world) const;
  [[nodiscard]] std::size_t kld_bound(std::size_t occupied_bins) const;

  OccupancyGrid frame_;  // geometry only
  std::vector<std::size_t> free_cells_;
  std::vector<float> hit_table_;  // z_hit * N(distance; 0, sigma) + z_rand / range_max, per cell
  LocalizerOptions options_;
  std::mt19937_64 rng_;
  std::vector<Particle> particles_;
  std::optional<Pose2> last_odometry_;  // at the last update
  bool first_scan_ = true;
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
};

}  // namespace mba::nav
