// Application files: anything but a clean FileError is a finding. Every
// file the input names reads as the paper's domain, so that inputs reach
// past the planning model into the task types' templates; the expressions
// of what reads are worked out too.
#include "application/application_file.hpp"
#include "application/paper_application.hpp"
#include "io/file_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text{reinterpret_cast<const char*>(data), size};
  try {
    const mba::app::Application a = mba::app::load_application(
        "fuzz/application.yaml", text,
        [](const std::filesystem::path&) { return std::string{mba::app::paper_domain_text()}; });
    const auto one = [](std::string_view) -> std::optional<double> { return 1.0; };
    for (const auto& t : a.types) {
      for (const auto& s : t.recipe) (void)s.stay.seconds.evaluate(one);
      if (!t.planning) continue;
      for (const auto& f : t.planning->fluents) (void)f.value.evaluate(one);
      if (t.planning->window) (void)t.planning->window->closes.evaluate(one);
    }
  } catch (const mba::FileError&) {
  }
  return 0;
}
