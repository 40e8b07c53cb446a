#pragma once

// The peer planners (OPTIC, POPF), where this machine has them: by the
// environment variable (MBA_OPTIC, MBA_POPF: the binary's path), else on
// PATH (docs/PEER_PLANNERS.md says where to get them); tests that need them
// are skipped, with a message, where they are absent.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>

namespace mba::test {

struct PeerPlanner {
  const char* preset;    // the engine's name: "optic", "popf"
  const char* variable;  // MBA_OPTIC
  const char* program;   // optic-clp
  const char* options;   // what the preset passes before {domain} {problem}
};

// CTest's names carry the parameter as printed: the preset, not bytes.
inline void PrintTo(const PeerPlanner& peer, std::ostream* out) { *out << peer.preset; }

inline constexpr PeerPlanner kOptic{"optic", "MBA_OPTIC", "optic-clp", "-N"};
inline constexpr PeerPlanner kPopf{"popf", "MBA_POPF", "popf", ""};

inline std::optional<std::filesystem::path> find_peer(const PeerPlanner& peer) {
  if (const char* given = std::getenv(peer.variable); given != nullptr && *given != '\0') {
    if (std::filesystem::is_regular_file(given)) return std::filesystem::path{given};
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs{path != nullptr ? path : ""};
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::filesystem::path candidate = std::filesystem::path{dir} / peer.program;
    if (!dir.empty() && std::filesystem::is_regular_file(candidate)) return candidate;
  }
  return std::nullopt;
}

// The preset's command with the binary found.
inline std::string peer_command(const PeerPlanner& peer, const std::filesystem::path& binary) {
  return binary.string() + (*peer.options != '\0' ? std::string{" "} + peer.options : "") + " {domain} {problem}";
}

inline std::string peer_missing(const PeerPlanner& peer) {
  return std::string{peer.program} + " not found: set " + peer.variable +
         " to its path or put it on PATH (docs/PEER_PLANNERS.md)";
}

// Names a parameterised test by the peer it runs ("optic", "popf").
struct PeerName {
  template <class ParamInfo>
  std::string operator()(const ParamInfo& info) const {
    return info.param.preset;
  }
};

}  // namespace mba::test
