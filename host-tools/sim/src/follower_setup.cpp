#include <fstream>
#include <sstream>

#include "tandem/follower/follower_config.hpp"
#include "tandem/sim/closed_loop.hpp"

namespace tandem::sim {

follower::FollowerConfig follower_config_for(const Scenario& s, const std::string& source_dir) {
  follower::FollowerConfig c;
  if (s.follower_config.empty()) return c;
  const std::string path =
      s.follower_config[0] == '/' ? s.follower_config : source_dir + "/" + s.follower_config;
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ScenarioError("key 'follower.config': cannot read '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  try {
    follower::apply_follower_yaml(text.str(), path, &c);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(e.what());
  }
  return c;
}

}  // namespace tandem::sim
