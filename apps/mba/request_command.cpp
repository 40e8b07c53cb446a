// `mba request ...`: sends one request to a running MBA (guard, deliver,
// a task of any declared type, cancel, planner on|off) and prints its
// answer (docs/ROS2.md).
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/request_messages.hpp"
#include "commands.hpp"
#include "geometry/mission_time.hpp"
#include "net/dds_error.hpp"
#include "net/fields.hpp"
#include "net/reader.hpp"
#include "net/writer.hpp"
#include "network_options.hpp"
#include "number_checks.hpp"

namespace mba::cli {
namespace {

struct RequestCommandOptions {
  std::string kind;  // the subcommand given
  std::string area;
  std::string start;
  std::optional<double> duration;
  std::string from;
  std::string to;
  std::optional<double> priority;
  std::string id;
  std::string planner;              // on or off
  std::string type;                 // task
  std::vector<std::string> params;  // task: name=value
  double timeout = 5.0;
  NetworkOptions network;
};

// Bad arguments: the message, and exit status 2.
class BadArgument : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The parser of what follows `mba request`. It is an application of its
// own, run from the subcommand's callback, so that every bad argument
// (CLI11's included) exits with status 2 rather than CLI11's own codes.
std::unique_ptr<CLI::App> make_parser(RequestCommandOptions& o) {
  auto app = std::make_unique<CLI::App>("Send a request to a running MBA and print its answer", "mba request");
  app->require_subcommand(1);
  app->fallthrough();  // --domain, --timeout ... may come after the kind too
  add_network_options(*app, o.network);
  app->add_option("--timeout", o.timeout, "Seconds to wait for an MBA to answer (default 5)")
      ->check(finite_between(0.001, 86'400));
  const auto id = [&o](CLI::App* kind) {
    kind->add_option("--id", o.id, "The request's id, for its answer and a later cancel (default: one is made)");
  };
  const auto priority = [&o](CLI::App* kind) {
    kind->add_option("--priority", o.priority,
                     "Its value to the planner when not all can be done (default: its kind's)");
  };
  CLI::App* guard = app->add_subcommand("guard", "Guard a waypoint from a time, for a duration");
  guard->add_option("--area", o.area, "The waypoint to guard")->required();
  guard->add_option("--start", o.start, "When, in mission time: mm:ss or seconds")->required();
  guard->add_option("--duration", o.duration, "How long, in seconds")->required();
  priority(guard);
  id(guard);
  CLI::App* deliver = app->add_subcommand("deliver", "Take a message from one waypoint to another");
  deliver->add_option("--from", o.from, "Where the message is got")->required();
  deliver->add_option("--to", o.to, "Where it is given")->required();
  priority(deliver);
  id(deliver);
  CLI::App* task = app->add_subcommand("task", "A task of any type the robot's application declares");
  task->add_option("--type", o.type, "The task type, e.g. Register (`mba tasks --app FILE` lists them)")->required();
  task->add_option("--param", o.params, "A parameter as name=value, e.g. opens=2:00; once for each")
      ->type_name("NAME=VALUE");
  priority(task);
  id(task);
  CLI::App* cancel = app->add_subcommand("cancel", "Cancel an earlier request");
  cancel->add_option("--id", o.id, "The id of the request to cancel")->required();
  CLI::App* planner = app->add_subcommand("planner", "Switch the planner (the Plan motivation) on or off");
  planner->add_option("SWITCH", o.planner, "on or off")->required()->check(CLI::IsMember({"on", "off"}));
  for (CLI::App* kind : {guard, deliver, task, cancel, planner}) {
    kind->callback([&o, kind] { o.kind = kind->get_name(); });
  }
  app->footer(
      "Examples:\n"
      "  mba request guard --area p6 --start 4:19 --duration 360 --id guard1\n"
      "  mba request deliver --from p3 --to p8\n"
      "  mba request task --type Register --param desk=desk --param opens=2:00 --param closes=28:00\n"
      "  mba request cancel --id guard1\n"
      "  mba request planner on\n"
      "Prints `accepted: task 12 (guard1)` or `refused: REASON`. Exit 0 when accepted, 1 when refused or when no MBA "
      "answered in time, 2 on bad arguments.");
  return app;
}

// An id of its own when none is given: the answer is matched by it.
std::string made_id(const std::string& kind) {
  std::random_device random;
  return fmt::format("{}-{:06x}", kind, random() & 0xffffffU);
}

double finite(std::optional<double> value, const char* option) {
  if (!value || !std::isfinite(*value)) throw BadArgument(fmt::format("{}: expected a number", option));
  return *value;
}

IncomingRequest request_of(const RequestCommandOptions& o) {
  IncomingRequest r;
  const std::optional<double> priority = o.priority ? std::optional{finite(o.priority, "--priority")} : std::nullopt;
  if (o.kind == "guard") {
    const auto start = parse_mission_time(o.start);
    if (!start) throw BadArgument(fmt::format("--start: expected mm:ss or seconds of mission time, got '{}'", o.start));
    const double duration = finite(o.duration, "--duration");
    if (duration <= 0.0 || duration > kMaxRequestSeconds)
      throw BadArgument(fmt::format("--duration: expected a positive number of seconds, got {}", duration));
    r.what = as_text(guard_request(o.area, *start, seconds(duration), priority));
  } else if (o.kind == "deliver") {
    r.what = as_text(delivery_request(o.from, o.to, priority));
  } else if (o.kind == "task") {
    NamedTaskRequest t{o.type, {}, priority};
    for (const std::string& p : o.params) {
      const auto equals = p.find('=');
      if (equals == std::string::npos || equals == 0)
        throw BadArgument(fmt::format("--param: expected NAME=VALUE, got '{}'", p));
      const std::string name = p.substr(0, equals);
      if (std::ranges::find(t.params, name, &std::pair<std::string, std::string>::first) != t.params.end())
        throw BadArgument(fmt::format("--param: '{}' is given twice", name));
      t.params.emplace_back(name, p.substr(equals + 1));
    }
    r.what = std::move(t);
  } else if (o.kind == "cancel") {
    r.what = CancelRequest{o.id};
  } else {
    r.what = PlannerRequest{o.planner == "on"};
  }
  // A cancel's --id names its target; its own id is made.
  r.id = o.kind != "cancel" && !o.id.empty() ? o.id : made_id(o.kind);
  return r;
}

std::string accepted_line(const IncomingRequest& r, const RequestAnswer& a) {
  if (a.task) return fmt::format("accepted: task {} ({})", a.task.value, a.request_id);
  if (const auto* c = std::get_if<CancelRequest>(&r.what))
    return fmt::format("accepted: {} cancelled ({})", c->id, a.request_id);
  if (const auto* p = std::get_if<PlannerRequest>(&r.what))
    return fmt::format("accepted: planner {} ({})", p->on ? "on" : "off", a.request_id);
  return fmt::format("accepted ({})", a.request_id);
}

// Sends the request and waits for its answer; 0 accepted, 1 refused or no answer.
int send(const IncomingRequest& r, const RequestCommandOptions& o) {
  using clock = std::chrono::steady_clock;
  const auto deadline =
      clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(o.timeout));
  const auto left = [&] { return std::max(clock::duration::zero(), deadline - clock::now()); };
  const auto participant = make_participant(o.network);
  const auto names = topic_names(o.network);
  // The answers' reader before the requests' writer: it is announced first,
  // so an MBA that hears the request knows where to send the answer.
  net::Reader answers{*participant, names, net::topics::request_answer};
  net::Writer requests{*participant, names, net::topics::request};
  const bool heard =
      requests.wait_for_readers(1, left()) && answers.wait_for_writers(1, left()) && requests.write(request_message(r));
  while (heard && left() > clock::duration::zero()) {
    for (const auto& sample : answers.take()) {
      if (net::text(sample->request_id) != r.id) continue;  // another sender's
      const RequestAnswer a = read_answer(*sample);
      fmt::print("{}\n", a.accepted ? accepted_line(r, a) : fmt::format("refused: {}", a.reason));
      return a.accepted ? 0 : 1;
    }
    (void)answers.wait(left());
  }
  fmt::print(stderr, "mba request: no MBA answered within {:g} s on DDS domain {}\n", o.timeout, participant->domain());
  return 1;
}

int run_request(const std::vector<std::string>& args) {
  RequestCommandOptions o;
  const auto parser = make_parser(o);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // as CLI11 takes a vector
  try {
    parser->parse(reversed);
  } catch (const CLI::CallForHelp& e) {
    return parser->exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown kind as no kind at all: say which it was.
    const auto extras = parser->remaining();
    std::string why = e.what();
    if (!extras.empty()) why = fmt::format("unexpected argument '{}'", extras.front());
    if (!extras.empty() && parser->get_subcommands().empty() && !extras.front().starts_with('-'))
      why = fmt::format("unknown kind '{}' (expected guard, deliver, task, cancel or planner)", extras.front());
    fmt::print(stderr, "mba request: {}\nRun `mba request --help` for the options.\n", why);
    return 2;
  }
  try {
    return send(request_of(o), o);
  } catch (const BadArgument& e) {
    fmt::print(stderr, "mba request: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // ROS_DOMAIN_ID, --remap
    fmt::print(stderr, "mba request: {}\n", e.what());
    return 2;
  } catch (const net::DdsError& e) {
    fmt::print(stderr, "mba request: {}\n", e.what());
    return 2;
  }
}

}  // namespace

void add_request_command(CLI::App& app, int& exit_status) {
  CLI::App* cmd = app.add_subcommand(
      "request", "Send a request (guard, deliver, task, cancel, planner on|off) to a running MBA and print its answer");
  // Everything after `request` goes to its own parser (make_parser), --help included.
  cmd->prefix_command();
  cmd->set_help_flag();
  cmd->callback([cmd, &exit_status] { exit_status = run_request(cmd->remaining()); });
}

}  // namespace mba::cli
