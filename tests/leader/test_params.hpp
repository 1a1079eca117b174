// Building parameter sets for the leader's unit tests.
#pragma once

#include <catch2/catch.hpp>
#include <initializer_list>
#include <utility>

#include "tandem/leader/params.hpp"

namespace tandem::leader::test {

inline Params params(std::initializer_list<std::pair<ParamId, int>> values) {
  Params p;
  for (const auto& [id, v] : values) {
    INFO("parameter index " << static_cast<int>(id) << " value " << v);
    REQUIRE(p.set(static_cast<uint8_t>(id), v) == msg::ParamStatus::Ok);
  }
  return p;
}

}  // namespace tandem::leader::test
