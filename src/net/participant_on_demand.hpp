#pragma once

#include <functional>
#include <memory>

#include "net/participant.hpp"

namespace mba::net {

// A process's DDS participant, made the first time a part needs one: a
// run joins the network only when something in it talks there (a robot
// on DDS, a planner in a process of its own), whatever the part is called.
class ParticipantOnDemand {
 public:
  using Make = std::function<std::unique_ptr<Participant>()>;
  explicit ParticipantOnDemand(Make make) : make_(std::move(make)) {}

  // Makes it on the first call (what `make` throws, it throws).
  [[nodiscard]] const Participant& get();
  // Null until get() has made it.
  [[nodiscard]] const Participant* made() const { return participant_.get(); }

 private:
  Make make_;
  std::unique_ptr<Participant> participant_;
};

}  // namespace mba::net
