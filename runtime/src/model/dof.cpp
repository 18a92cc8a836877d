// SPDX-License-Identifier: MIT
#include "dactyl/model/dof.h"

#include <array>
#include <cassert>

#include "dactyl/model/phase.h"

namespace dactyl {
namespace {

constexpr DofUnit kDeg = DofUnit::kDegrees;
constexpr DofUnit kCm = DofUnit::kCentimetres;

// Limits and their sources are tabulated in docs/dofs.md.
constexpr std::array<DofInfo, kDofCount> kDofs = {{
    {"hand_tx", kCm, -30, 30, "Hand", "Hand left/right"},
    {"hand_ty", kCm, -30, 30, "Hand", "Hand down/up"},
    {"hand_y", kDeg, -90, 90, "Hand", "Forearm rotation"},
    {"wrist_z", kDeg, -30, 20, "Wrist", "Wrist deviation"},
    {"wrist_x", kDeg, -70, 80, "Wrist", "Wrist flexion"},
    {"thumb_1x", kDeg, -20, 60, "Thumb", "Thumb CMC flexion"},
    {"thumb_1y", kDeg, -30, 60, "Thumb", "Thumb CMC rotation"},
    {"thumb_1z", kDeg, -15, 70, "Thumb", "Thumb CMC abduction"},
    {"thumb_2x", kDeg, -10, 75, "Thumb", "Thumb MCP flexion"},
    {"index_1z", kDeg, -20, 30, "Index", "Index MCP abduction"},
    {"index_1x", kDeg, -30, 100, "Index", "Index MCP flexion"},
    {"index_2x", kDeg, 0, 110, "Index", "Index PIP flexion"},
    {"middle_1z", kDeg, -15, 15, "Middle", "Middle MCP abduction"},
    {"middle_1x", kDeg, -30, 100, "Middle", "Middle MCP flexion"},
    {"middle_2x", kDeg, 0, 110, "Middle", "Middle PIP flexion"},
    {"ring_1z", kDeg, -20, 15, "Ring", "Ring MCP abduction"},
    {"ring_1x", kDeg, -30, 100, "Ring", "Ring MCP flexion"},
    {"ring_2x", kDeg, 0, 110, "Ring", "Ring PIP flexion"},
    {"pinky_1z", kDeg, -35, 15, "Pinky", "Pinky MCP abduction"},
    {"pinky_1x", kDeg, -30, 100, "Pinky", "Pinky MCP flexion"},
    {"pinky_2x", kDeg, 0, 110, "Pinky", "Pinky PIP flexion"},
}};

}  // namespace

const DofInfo& GetDofInfo(int i) {
  assert(i >= 0 && i < kDofCount);
  return kDofs[i];
}

std::optional<int> FindDof(std::string_view name) {
  for (int i = 0; i < kDofCount; ++i) {
    if (kDofs[i].name == name) return i;
  }
  return std::nullopt;
}

std::string_view UnitSymbol(DofUnit unit) { return unit == DofUnit::kDegrees ? "deg" : "cm"; }

bool IsWithinLimits(const Phase& phase) {
  for (int i = 0; i < kDofCount; ++i) {
    if (!(phase[i] >= kDofs[i].min && phase[i] <= kDofs[i].max)) return false;
  }
  return true;
}

}  // namespace dactyl
