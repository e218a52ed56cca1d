# Writes OUTPUT, a C++ file defining pab::runner::gitDescribe(), from
# `git describe` of ROOT. Run by every build (target pab_git_identity); the
# file is rewritten only when the text changes, so a build after a commit
# recompiles that one file and a build without one recompiles nothing.
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${ROOT}
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR NOT describe)
  set(describe unknown)  # not a git checkout (a source tarball), or no git
endif()
string(REPLACE "\\" "\\\\" describe "${describe}")  # into a C++ string literal: backslashes and quotes escaped
string(REPLACE "\"" "\\\"" describe "${describe}")
set(text "// Generated at build time by runner/cmake/git_identity.cmake.\n#include \"git_identity.hpp\"\n\nconst char* pab::runner::gitDescribe() { return \"${describe}\"; }\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT "${previous}" STREQUAL "${text}")
  file(WRITE ${OUTPUT} "${text}")
endif()
