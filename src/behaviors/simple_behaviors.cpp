#include "behaviors/simple_behaviors.hpp"

namespace mba::behaviors {

Move::Move(Settings& s) : speed_(s.number("speed", 0.3, {0.01, 10}, "m/s forward")) {}

BehaviorOutput Move::compute(const Percepts&, TimePoint) { return {MotorCommand{speed_, 0.0}, {}, {}}; }

BehaviorOutput Rest::compute(const Percepts&, TimePoint) { return {MotorCommand{0.0, 0.0}, {}, {}}; }

}  // namespace mba::behaviors
