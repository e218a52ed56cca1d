# Runs as `cmake -P`: runner/cmake/git_identity.cmake on a scratch git
# repository names its commit, marks uncommitted changes "-dirty", follows a
# new commit, and leaves its output untouched when nothing changed (so a
# build without a commit recompiles nothing).
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR}/repo)
set(output ${WORK_DIR}/git_identity.cpp)

function(git)
  execute_process(COMMAND git -c user.name=pab -c user.email=pab@example.invalid ${ARGN}
                  WORKING_DIRECTORY ${WORK_DIR}/repo RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git ${ARGN} failed (${rc}): ${err}")
  endif()
  set(git_output "${out}" PARENT_SCOPE)
endfunction()

function(identity expected)
  execute_process(COMMAND ${CMAKE_COMMAND} -DOUTPUT=${output} -DROOT=${WORK_DIR}/repo -P ${SCRIPT}
                  RESULT_VARIABLE rc)
  file(READ ${output} text)
  if(NOT rc EQUAL 0 OR NOT text MATCHES "return \"${expected}\";")
    message(FATAL_ERROR "expected the identity '${expected}', got (${rc}):\n${text}")
  endif()
endfunction()

git(init -q)
file(WRITE ${WORK_DIR}/repo/source.txt "one\n")
git(add source.txt)
git(commit -q -m first)
git(rev-parse --short HEAD)
set(first ${git_output})
identity(${first})

file(TIMESTAMP ${output} written "%s")
execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
identity(${first})
file(TIMESTAMP ${output} again "%s")
if(NOT written STREQUAL again)
  message(FATAL_ERROR "the identity did not change, yet the file was rewritten (${written} -> ${again})")
endif()

file(WRITE ${WORK_DIR}/repo/source.txt "two\n")
identity(${first}-dirty)
git(commit -q -a -m second)
git(rev-parse --short HEAD)
identity(${git_output})
message(STATUS "git identity: ${first} -> ${git_output}")
