# SPDX-License-Identifier: MIT
# The gesture editor. core/ is the document model and its undo history (no
# ImGui); the ImGui panels and app come on top of it.
add_subdirectory(core)
