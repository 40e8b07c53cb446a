// Publishing from another process, over UDP on 127.0.0.1 with the loopback
// configuration: what the in-process tests cannot show (Cyclone delivers
// inside a process without the network).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "net/geometry_conversions.hpp"
#include "net/loopback_config.hpp"
#include "net/percept_conversions.hpp"
#include "net/reader.hpp"
#include "net/writer.hpp"
#include "take_until.hpp"
#include "test_domains.hpp"

namespace mba::net {
namespace {

using namespace std::chrono_literals;
using test::take_until;

// Runs `publish` in a child process forked before this process opens any
// DDS entity; returns its pid. The child exits with `publish`'s status.
template <class F>
pid_t publish_from_child(F publish) {
  const pid_t pid = fork();
  if (pid == 0) {
    int status = 4;
    try {
      status = publish();
    } catch (...) {
    }
    _exit(status);  // no atexit handlers: the parent's, copied, are not the child's
  }
  return pid;
}

int wait_child(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CrossProcess, ReliableCommands) {
  const std::uint32_t domain = test_domain::across_reliable;
  const pid_t child = publish_from_child([domain] {
    const Participant p{domain, loopback_config()};
    Writer writer{p, TopicNames{}, topics::cmd_vel};
    if (!writer.wait_for_readers(1, 20s)) return 3;
    // As many as the history keeps (keep last 10): reliable delivery then
    // brings every one, in order, lost datagrams or not.
    for (int i = 0; i < 10; ++i)
      if (!writer.write(to_ros_twist({0.01 * i, 0.0}))) return 5;
    return writer.wait_for_acknowledgments(20s) ? 0 : 6;
  });
  ASSERT_GT(child, 0);
  const Participant p{domain, loopback_config()};
  Reader reader{p, TopicNames{}, topics::cmd_vel};
  const auto got = take_until(reader, 10, 20s);
  EXPECT_EQ(wait_child(child), 0);
  ASSERT_EQ(got.size(), 10U);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_DOUBLE_EQ(got[i]->linear.x, 0.01 * static_cast<double>(i));
}

TEST(CrossProcess, BestEffortScans) {
  const std::uint32_t domain = test_domain::across_best_effort;
  const pid_t child = publish_from_child([domain] {
    const Participant p{domain, loopback_config()};
    Writer writer{p, TopicNames{}, topics::scan};
    if (!writer.wait_for_readers(1, 20s)) return 3;
    // Best effort: a burst may lose some on a loaded machine, so the child
    // keeps publishing, at 100 Hz, until the reader has gone away.
    LaserScan scan;
    scan.range_max = 8.0;
    scan.ranges.assign(181, 3.0);
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (writer.matched_readers() > 0 && std::chrono::steady_clock::now() < deadline) {
      if (!writer.write(to_ros_scan(scan))) return 5;
      std::this_thread::sleep_for(10ms);
    }
    return 0;
  });
  ASSERT_GT(child, 0);
  std::size_t ranges = 0;
  std::size_t count = 0;
  {
    const Participant p{domain, loopback_config()};
    Reader reader{p, TopicNames{}, topics::scan};
    const auto got = take_until(reader, 3, 20s);
    count = got.size();
    if (!got.empty()) ranges = from_ros_scan(*got[0]).ranges.size();
  }  // the reader goes: the child stops publishing
  EXPECT_EQ(wait_child(child), 0);
  EXPECT_EQ(count, 3U);
  EXPECT_EQ(ranges, 181U);
}

}  // namespace
}  // namespace mba::net
