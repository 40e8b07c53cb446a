#include "nav/sweep_cache.hpp"

#include <stdexcept>

namespace mba::nav {

const CostSweep& SweepCache::from(Cell start) {
  if (!map_->grid().contains(start)) throw std::out_of_range("SweepCache: a sweep from a cell off the map");
  const std::scoped_lock lock{mutex_};
  auto& sweep = sweeps_[map_->grid().index(start)];
  if (!sweep) sweep = std::make_unique<const CostSweep>(*map_, start);
  return *sweep;
}

std::size_t SweepCache::made() const {
  const std::scoped_lock lock{mutex_};
  return sweeps_.size();
}

}  // namespace mba::nav
