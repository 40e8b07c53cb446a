#include "net/participant_on_demand.hpp"

namespace mba::net {

const Participant& ParticipantOnDemand::get() {
  if (!participant_) participant_ = make_();
  return *participant_;
}

}  // namespace mba::net
