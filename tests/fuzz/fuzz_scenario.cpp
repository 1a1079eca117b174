// libFuzzer target: the simulation's scenario loader. The input up to the first NUL is
// scenario YAML; the rest, split at NUL bytes, are `--set key=value` overrides. The
// documented error is ScenarioError; any other exception, a crash or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tandem/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t yaml_end = text.find('\0');
  try {
    tandem::sim::FlatYaml flat = tandem::sim::flatten_yaml(text.substr(0, yaml_end), "fuzz.yaml");
    for (size_t start = yaml_end; start != std::string::npos && start < text.size();) {
      const size_t end = text.find('\0', start + 1);
      tandem::sim::apply_override(text.substr(start + 1, end - start - 1), &flat);
      start = end;
    }
    const tandem::sim::Scenario s = tandem::sim::scenario_from_flat(flat);
    (void)tandem::sim::to_string(s.shape);
    (void)tandem::sim::to_string(s.table);
  } catch (const tandem::sim::ScenarioError&) {
  }
  return 0;
}
