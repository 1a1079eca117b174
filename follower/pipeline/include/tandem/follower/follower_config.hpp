// The whole follower configuration and its strict YAML loader (follower/config/
// follower.yaml; docs/follower.md lists every key with its unit). Unknown keys, a key
// with the wrong unit suffix, a wrong type or an out-of-range value throw
// std::invalid_argument with one line naming the key. Camera, pattern and mount come
// from their own YAML files (tandem::camera / tandem::geometry loaders).
#pragma once

#include <string>

#include "tandem/follower/controller.hpp"
#include "tandem/follower/frame_pipeline.hpp"
#include "tandem/follower/pose_filter.hpp"
#include "tandem/follower/supervisor.hpp"

namespace tandem::follower {

struct FollowerConfig {
  PipelineConfig pipeline;
  FilterConfig filter;
  ControllerConfig controller;
  SupervisorConfig supervisor;
};

// Parses follower.yaml text; keys that are absent keep FollowerConfig's defaults.
// `source` (e.g. the file name) starts every error message.
FollowerConfig parse_follower_yaml(const std::string& yaml_text,
                                   const std::string& source = "follower.yaml");
// Applies the YAML on top of `base` (e.g. one whose camera came from camera_info.yaml).
void apply_follower_yaml(const std::string& yaml_text, const std::string& source,
                         FollowerConfig* base);

}  // namespace tandem::follower
