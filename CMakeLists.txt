cmake_minimum_required(VERSION 3.16)
project(mobmanip VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Kinematics of a rocker-bogie mobile manipulator, and an ODE simulator built on it")

# Embedding detection: options default on only when this is the top-level project.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(MOBMANIP_TOP_LEVEL ON)
else()
  set(MOBMANIP_TOP_LEVEL OFF)
endif()

option(MOBMANIP_BUILD_TESTS "Build the GoogleTest suite" ${MOBMANIP_TOP_LEVEL})
option(MOBMANIP_BUILD_BENCHMARKS "Build mobmanip_bench (Google Benchmark)" OFF)
option(MOBMANIP_BUILD_SIM "Build mobmanip_sim, mobmanip_render and rover_sim" ${MOBMANIP_TOP_LEVEL})
option(MOBMANIP_BUILD_EXAMPLES "Build the example programs" ${MOBMANIP_TOP_LEVEL})
option(MOBMANIP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(MOBMANIP_BUILD_PYTHON "Build the Python package's extension module (pip install . sets it)" OFF)
option(MOBMANIP_BUILD_FUZZERS "Build the libFuzzer harnesses fuzz_* (clang; scripts/fuzz.sh)" OFF)
# rover_sim --replay-html's viewer script (web/): built with node and npm, off when they are missing; the
# Python package's build (which ships no rover_sim) leaves it out by default
if(MOBMANIP_BUILD_PYTHON)
  set(mobmanip_web_default OFF)
else()
  set(mobmanip_web_default ${MOBMANIP_TOP_LEVEL})
endif()
option(MOBMANIP_BUILD_WEB_VIEWER "Build the replay page's viewer (three.js, esbuild: node and npm)" ${mobmanip_web_default})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(cmake/MobmanipWarnings.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(MOBMANIP_BUILD_TESTS)
  enable_testing()  # before any add_subdirectory, so that examples/ and benchmark/ can register tests
endif()

# ---- the kinematics library: header-centric, Eigen only --------------------------------------------
add_library(mobmanip INTERFACE)
add_library(mobmanip::mobmanip ALIAS mobmanip)
target_include_directories(mobmanip INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mobmanip INTERFACE Eigen3::Eigen)
target_compile_features(mobmanip INTERFACE cxx_std_17)

if(MOBMANIP_BUILD_SIM)
  add_subdirectory(src)
  add_subdirectory(apps/rover_sim)
  if(MOBMANIP_BUILD_WEB_VIEWER)
    add_subdirectory(web)
  elseif(TARGET rover_sim)
    target_compile_definitions(rover_sim PRIVATE MOBMANIP_HAVE_WEB_VIEWER=0)
  endif()
endif()

if(MOBMANIP_BUILD_PYTHON)
  if(NOT MOBMANIP_BUILD_SIM)
    message(FATAL_ERROR "MOBMANIP_BUILD_PYTHON needs MOBMANIP_BUILD_SIM (the package binds the simulator)")
  endif()
  add_subdirectory(python)
endif()

if(MOBMANIP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(MOBMANIP_BUILD_TESTS)
  add_subdirectory(test)
endif()

if(MOBMANIP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# ---- install and package config ---------------------------------------------------------------------
# find_package(mobmanip [COMPONENTS sim render]): mobmanipTargets (the kinematics library) always, and one
# targets file per component built here; the config looks for a component's dependencies only when it is
# asked for (cmake/mobmanipDependencies.cmake, installed beside it).
include(CMakePackageConfigHelpers)
include(cmake/mobmanipDependencies.cmake)
set(MOBMANIP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mobmanip)
install(DIRECTORY include/mobmanip DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        PATTERN "sim" EXCLUDE PATTERN "render" EXCLUDE)
install(TARGETS mobmanip EXPORT mobmanipTargets)
install(EXPORT mobmanipTargets NAMESPACE mobmanip:: DESTINATION ${MOBMANIP_CMAKE_DIR})
set(MOBMANIP_COMPONENTS)
foreach(component sim render)
  if(TARGET mobmanip_${component})
    list(APPEND MOBMANIP_COMPONENTS ${component})
    # mobmanip::<component> from mobmanip<Component>Targets.cmake, and its headers
    mobmanip_component_export(${component} export)
    install(TARGETS mobmanip_${component} EXPORT ${export} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(EXPORT ${export} NAMESPACE mobmanip:: DESTINATION ${MOBMANIP_CMAKE_DIR})
    install(DIRECTORY include/mobmanip/${component} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mobmanip)
  endif()
endforeach()
get_property(MOBMANIP_RENDER_GL_BACKENDS GLOBAL PROPERTY MOBMANIP_RENDER_GL_BACKENDS)
configure_package_config_file(cmake/mobmanipConfig.cmake.in
  ${PROJECT_BINARY_DIR}/mobmanipConfig.cmake
  INSTALL_DESTINATION ${MOBMANIP_CMAKE_DIR})
# header-only without the components; their static libraries are built for this architecture
if(MOBMANIP_COMPONENTS)
  set(arch_independent)
else()
  set(arch_independent ARCH_INDEPENDENT)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mobmanipConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ${arch_independent})
install(FILES ${PROJECT_BINARY_DIR}/mobmanipConfig.cmake ${PROJECT_BINARY_DIR}/mobmanipConfigVersion.cmake
        cmake/mobmanipDependencies.cmake DESTINATION ${MOBMANIP_CMAKE_DIR})
configure_file(cmake/mobmanip.pc.in ${PROJECT_BINARY_DIR}/mobmanip.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/mobmanip.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
install(DIRECTORY worlds urdf meshes presets DESTINATION ${CMAKE_INSTALL_DATADIR}/mobmanip OPTIONAL)
