// SPDX-License-Identifier: MIT
// libFuzzer target: the rigged glTF hand's reader, against the bundled
// hand model; a skin it accepts passes ValidateSkin.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "dactyl/io/gltf_skin_io.h"
#include "dactyl/io/hand_model_io.h"

namespace {

const dactyl::HandModel& Model() {
  static const dactyl::HandModel model =
      *dactyl::LoadHandModel(std::string(DACTYL_SOURCE_DIR) + "/assets/hand/hand.json").value;
  return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::Skin> r = dactyl::ParseGltfSkin(bytes, "hand.glb", Model(), nullptr);
  if (r.value) {
    std::string why;
    if (!dactyl::ValidateSkin(*r.value, Model(), &why)) __builtin_trap();
  }
  return 0;
}
