// SPDX-License-Identifier: MIT
// libFuzzer target: the release-table XML loader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "dactyl/io/release_table_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  dactyl::ParseReleaseTable(text, "fuzz.xml");
  return 0;
}
