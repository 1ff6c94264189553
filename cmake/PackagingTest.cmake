# Installs the build tree to a staging prefix, then builds and runs examples/consumer against it with
# find_package(mobmanip): the check that a downstream project can use the installed package.
foreach(v SOURCE_DIR BINARY_DIR STAGE_DIR CMAKE_GENERATOR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "PackagingTest.cmake needs -D${v}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${STAGE_DIR}")
set(prefix "${STAGE_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

run(${CMAKE_COMMAND} --install "${BINARY_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${STAGE_DIR}/consumer" -G "${CMAKE_GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build "${STAGE_DIR}/consumer")
run("${STAGE_DIR}/consumer/mobmanip_consumer")
# the pkg-config file: relocatable (its prefix follows the install location), and usable by a compiler
set(pc "${prefix}/share/pkgconfig/mobmanip.pc")
if(NOT EXISTS "${pc}")
  message(FATAL_ERROR "the pkg-config file was not installed")
endif()
find_program(PKG_CONFIG pkg-config)
if(PKG_CONFIG)
  set(ENV{PKG_CONFIG_PATH} "${prefix}/share/pkgconfig")
  execute_process(COMMAND ${PKG_CONFIG} --cflags mobmanip OUTPUT_VARIABLE cflags RESULT_VARIABLE rc
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config --cflags mobmanip failed (rc ${rc})")
  endif()
  # compiling against the staged headers with only those flags proves the prefix follows the install
  file(WRITE "${STAGE_DIR}/pc_check.cpp" "#include <mobmanip/mobmanip.hpp>\nint main() { return mobmanip::PaperArm().reach_bound() > 0 ? 0 : 1; }\n")
  separate_arguments(flags UNIX_COMMAND "${cflags}")
  run(c++ -std=c++17 ${flags} "${STAGE_DIR}/pc_check.cpp" -o "${STAGE_DIR}/pc_check")
  run("${STAGE_DIR}/pc_check")
endif()
