// `mba echo TOPIC`: prints what is published on one of MBA's topics, as
// `ros2 topic echo` does, for users checking their wiring (docs/ROS2.md).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "net/dds_error.hpp"
#include "net/message_yaml.hpp"
#include "net/participant.hpp"
#include "net/reader.hpp"
#include "net/topic_names.hpp"
#include "net/topics.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"

namespace mba::cli {
namespace {

struct EchoOptions {
  std::string topic;
  NetworkOptions network;
  std::optional<int> count;
  std::optional<double> timeout;
  bool best_effort = false;
};

struct Listening {
  const net::Participant& participant;
  const net::TopicNames& names;
  const EchoOptions& options;
};

// Prints each message until --count of them, or until --timeout; 1 when the
// timeout came first.
template <net::Message T>
int echo(const Listening& l, const net::Topic<T>& topic) {
  // The topic's own QoS, as MBA's publishers offer it, with room for bursts:
  // reliable topics then lose nothing from the first message on. Best
  // effort and volatile match any publisher, but a message sent before this
  // reader is known to it is lost.
  net::QosProfile qos = l.options.best_effort ? net::qos::monitor : topic.qos;
  qos.depth = std::max(qos.depth, net::qos::monitor.depth);
  net::Reader<T> reader{l.participant, l.names, topic, qos};
  using clock = std::chrono::steady_clock;
  std::optional<clock::time_point> deadline;
  if (l.options.timeout)
    deadline =
        clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(*l.options.timeout));
  int printed = 0;
  for (;;) {
    for (const auto& sample : reader.take()) {
      fmt::print("{}---\n", net::to_yaml(*sample));
      std::fflush(stdout);
      if (++printed == l.options.count) return 0;
    }
    auto wait = std::chrono::nanoseconds{std::chrono::seconds{1}};
    if (deadline) {
      const auto left = *deadline - clock::now();
      if (left <= clock::duration::zero()) return l.options.count || printed == 0 ? 1 : 0;  // too few came
      wait = std::min(wait, std::chrono::duration_cast<std::chrono::nanoseconds>(left));
    }
    (void)reader.wait(wait);
  }
}

struct KnownTopic {
  std::string name;  // as the user types it
  std::string type;  // as ROS 2 writes it
  std::string qos;
  std::function<int(const Listening&)> echo;
};

template <net::Message T>
KnownTopic known(const net::Topic<T>& topic) {
  std::string_view name = topic.name;
  if (name.front() == '/') name.remove_prefix(1);
  return {std::string{name}, net::ros_type_name(net::type_name<T>()), net::describe(topic.qos),
          [topic](const Listening& l) { return echo(l, topic); }};
}

std::vector<KnownTopic> known_topics() {
  namespace t = net::topics;
  return {known(t::cmd_vel),
          known(t::scan),
          known(t::odom),
          known(t::amcl_pose),
          known(t::battery_state),
          known(t::clock),
          known(t::request),
          known(t::request_answer),
          known(t::task_events),
          known(t::decision),
          known(t::planning_request),
          known(t::planning_result)};
}

std::string topic_list(const std::vector<KnownTopic>& topics) {
  std::string out = "Topics (name, type, QoS of the publishers and of this reader):\n";
  for (const auto& t : topics) out += fmt::format("  {:<21} {:<44} {}\n", t.name, t.type, t.qos);
  return out;
}

int run_echo(const EchoOptions& o) {
  const auto topics = known_topics();
  std::string_view wanted = o.topic;
  if (!wanted.empty() && wanted.front() == '/') wanted.remove_prefix(1);
  const KnownTopic* topic = nullptr;
  for (const auto& t : topics)
    if (t.name == wanted) topic = &t;
  if (topic == nullptr) {
    std::string names;
    for (const auto& t : topics) names += (names.empty() ? "" : ", ") + t.name;
    fmt::print(stderr, "mba echo: unknown topic '{}' (known: {})\n", o.topic, names);
    return 2;
  }
  try {
    const net::TopicNames names = topic_names(o.network);
    const auto participant = make_participant(o.network);
    return topic->echo(Listening{*participant, names, o});
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "mba echo: {}\n", e.what());
    return 2;
  } catch (const net::DdsError& e) {
    fmt::print(stderr, "mba echo: {}\n", e.what());
    return 2;
  }
}

}  // namespace

void add_echo_command(CLI::App& app, int& exit_status) {
  auto o = std::make_shared<EchoOptions>();
  CLI::App* cmd = app.add_subcommand("echo", "Print what is published on a topic, as `ros2 topic echo` does");
  cmd->add_option("TOPIC", o->topic, "One of the topics below (cmd_vel, scan, mba/decision ...)")->required();
  cmd->add_option("--count", o->count, "Exit after this many messages")->check(CLI::PositiveNumber);
  cmd->add_option("--timeout", o->timeout, "Give up after this many seconds (exit 1 if the messages did not come)")
      ->check(finite_between(0.001, 86'400));
  cmd->add_flag("--best-effort", o->best_effort,
                "Listen best effort and volatile, to hear publishers with any QoS (the first messages may be missed)");
  add_network_options(*cmd, o->network);
  cmd->footer(topic_list(known_topics()) +
              "\nPrints each message's fields followed by ---. Exit 0 when done, 1 when --timeout passed first, "
              "2 on bad input.");
  cmd->callback([o, &exit_status] { exit_status = run_echo(*o); });
}

}  // namespace mba::cli
