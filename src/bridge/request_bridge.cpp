#include "bridge/request_bridge.hpp"

#include <fmt/format.h>

#include "bridge/request_messages.hpp"
#include "net/fields.hpp"

namespace mba {

RequestBridge::RequestBridge(const net::Participant& participant, const net::TopicNames& names)
    : requests_(participant, names, net::topics::request), answers_(participant, names, net::topics::request_answer) {}

void RequestBridge::poll(RequestInbox& inbox) {
  for (const auto& sample : requests_.take()) {
    ++counts_.received;
    ReadRequest read = read_request(*sample);
    if (!read.request) {
      ++counts_.unreadable;
      inbox.answer({std::string{net::text(sample->request_id)}, false, {}, std::move(read.refusal)});
      continue;
    }
    std::string id = read.request->id;
    if (!inbox.push(std::move(*read.request))) {
      // Said rather than left unanswered, so that a sender knows at once
      // that it may send again.
      ++counts_.busy;
      inbox.answer({std::move(id),
                    false,
                    {},
                    fmt::format("busy: {} requests are waiting already; try again later", inbox.capacity())});
    }
  }
  publish(inbox);
}

void RequestBridge::publish(RequestInbox& inbox) {
  const auto answers = inbox.take_answers(kAnswersPerPoll);
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (!answers_.write(answer_message(answers[i]))) {
      // A reader that has not taken up the earlier answers for the
      // writer's 100 ms: the rest would block as long each, so they go.
      counts_.unpublished += answers.size() - i;
      return;
    }
    ++counts_.answered;
  }
}

}  // namespace mba
