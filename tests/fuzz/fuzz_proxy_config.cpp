// libFuzzer target: drone-proxy's config file parser and validation, and its argument
// parser (the input split at NUL bytes into argv).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tandem/proxy/proxy_args.hpp"
#include "tandem/proxy/proxy_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  tandem::proxy::ProxyConfig c;
  (void)tandem::proxy::parse_config_text(c, text);
  (void)tandem::proxy::validate(c);
  std::vector<std::string> words{"drone-proxy"};
  size_t start = 0;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\0') {
      words.push_back(text.substr(start, i - start));
      start = i + 1;
    }
  }
  std::vector<const char*> argv;
  for (const auto& w : words)
    argv.push_back(w.c_str());
  tandem::proxy::ProxyArgs a;
  (void)tandem::proxy::parse_proxy_args(static_cast<int>(argv.size()), argv.data(), &a);
  return 0;
}
