// tools/cyclonedds-loopback.xml, for users' CYCLONEDDS_URI, is the
// configuration the tests run on.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "net/loopback_config.hpp"

namespace mba::net {
namespace {

TEST(LoopbackConfig, ToolsFileIsTheTestsConfiguration) {
  std::ifstream file{std::string{MBA_SOURCE_DIR} + "/tools/cyclonedds-loopback.xml"};
  ASSERT_TRUE(file);
  std::stringstream text;
  text << file.rdbuf();
  std::string xml = text.str();
  // Without the declaration, comments and layout.
  auto strip = [](std::string s) {
    for (const auto& [open, close] : {std::pair{"<?", "?>"}, std::pair{"<!--", "-->"}}) {
      for (auto at = s.find(open); at != std::string::npos; at = s.find(open))
        s.erase(at, s.find(close, at) + std::string{close}.size() - at);
    }
    std::string out;
    for (const char c : s)
      if (c != ' ' && c != '\n') out += c;
    return out;
  };
  EXPECT_EQ(strip(xml), strip(std::string{loopback_config()}));
}

}  // namespace
}  // namespace mba::net
