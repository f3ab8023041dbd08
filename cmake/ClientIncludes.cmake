cmake_minimum_required(VERSION 3.25)
# Fails if a file of a client (${DIR}/${CLIENT}: app/ or widgets/) includes a header of core/
# other than core/session/'s or one of ${ALLOWED} (the value headers docs/architecture.md names,
# "folder/Header.h", comma-separated), however the include is spelled: "folder/x.h",
# <folder/x.h>, "../core/folder/x.h". The clients reach core's use cases through core/session.
# Run by CMakeLists.txt whenever a client's file changes; tests/layers/ feeds it each spelling.
string(REPLACE "," ";" allowed "${ALLOWED}")
file(GLOB_RECURSE files ${DIR}/${CLIENT}/*.h ${DIR}/${CLIENT}/*.cpp)
set(bad "")
foreach(f IN LISTS files)
  file(STRINGS ${f} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<][^\">]*/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]*)[\">].*" "\\1" path "${line}")
    string(REGEX REPLACE "^(\\./|\\.\\./)+" "" path "${path}")
    string(REGEX REPLACE "^core/" "" path "${path}")
    string(REGEX REPLACE "/.*" "" folder "${path}")
    if(NOT folder OR NOT IS_DIRECTORY ${DIR}/core/${folder} OR folder STREQUAL "session")
      continue()
    endif()
    if(NOT path IN_LIST allowed)
      file(RELATIVE_PATH shown ${DIR} ${f})
      string(APPEND bad "\n  ${shown}: ${line}")
    endif()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "${CLIENT}/ reaches into core past core/session (a use case belongs in core/session; "
                      "the value headers a client may include are listed in docs/architecture.md):${bad}")
endif()
if(STAMP)
  file(TOUCH ${STAMP})
endif()
