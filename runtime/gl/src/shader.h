// SPDX-License-Identifier: MIT
// Compiling GLSL programs.
#ifndef DACTYL_GL_SRC_SHADER_H_
#define DACTYL_GL_SRC_SHADER_H_

#include <string>

namespace dactyl::gl::internal {

// Links a program from vertex and fragment source; 0 with `error` holding
// the driver's log when compiling or linking fails.
unsigned CompileProgram(const char* vertex, const char* fragment, std::string* error);

}  // namespace dactyl::gl::internal

#endif  // DACTYL_GL_SRC_SHADER_H_
