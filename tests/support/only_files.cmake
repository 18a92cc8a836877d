# SPDX-License-Identifier: MIT
# only_files(DIR NAME...): fails unless DIR holds exactly the files NAME...
# (hidden ones included): the CLI tests' check that a refused or failed
# write left nothing, not even a temporary file, beside its target.
function(only_files dir)
  file(GLOB present RELATIVE "${dir}" "${dir}/*" "${dir}/.*")
  list(SORT present)
  set(expected ${ARGN})
  list(SORT expected)
  if(NOT "${present}" STREQUAL "${expected}")
    message(FATAL_ERROR "${dir} holds '${present}', expected '${expected}'")
  endif()
endfunction()
