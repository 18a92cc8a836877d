// SPDX-License-Identifier: MIT
// libFuzzer target: the hand-model JSON loader; a model it accepts must be
// usable by forward kinematics.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "dactyl/io/hand_model_io.h"
#include "dactyl/model/forward_kinematics.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::HandModel> r = dactyl::ParseHandModel(text, "hand.json");
  if (r.value) {
    std::vector<dactyl::Transform> nodes(r.value->node_count());
    dactyl::Phase rest;
    dactyl::ComputeForwardKinematics(*r.value, rest, nodes.data(), static_cast<int>(nodes.size()));
  }
  return 0;
}
