// SPDX-License-Identifier: MIT
// libFuzzer target: the alphabet manifest (alphabet.json) loader; every
// letter file it accepts must be a safe name inside the alphabet folder.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dactyl/io/alphabet_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::Result<dactyl::Alphabet> r = dactyl::ParseManifest(text, "alphabet.json");
  if (r.value) {
    for (const dactyl::Letter& l : r.value->letters) {
      if (!dactyl::IsSafeFileName(l.file)) __builtin_trap();
    }
  }
  return 0;
}
