// libFuzzer target: the scenario loader. Any input gives a scenario or one error
// "NAME: /pointer: message"; a loaded scenario writes back to text that reads to the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "gaplan/io/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const gaplan::LoadedScenario a = gaplan::parseScenario(text, "fuzz.json");
  if (!a.scenario) {
    if (a.error.rfind("fuzz.json: /", 0) != 0) std::abort();  // one message naming file and pointer
    return 0;
  }
  if (!a.error.empty()) std::abort();
  const std::string again = gaplan::scenarioToJson(*a.scenario);
  const gaplan::LoadedScenario b = gaplan::parseScenario(again, "again.json");
  if (!b.scenario || gaplan::scenarioToJson(*b.scenario) != again) std::abort();
  return 0;
}
