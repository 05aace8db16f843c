# ccm — convex constrained meshes: resolution-independent superpixels.
# The library is every src/*/*.cpp except src/cli/ (the same set the one-line compiler command in
# the README builds), so the CMake build and the plain build can never disagree about what is in it.
cmake_minimum_required(VERSION 3.16)

file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/src/ccm/version.hpp" _ccm_version_lines
     REGEX "#define CCM_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _ccm_version_lines)
  if(_line MATCHES "#define CCM_VERSION_(MAJOR|MINOR|PATCH) ([0-9]+)")
    set(_ccm_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
  endif()
endforeach()
project(ccm VERSION ${_ccm_MAJOR}.${_ccm_MINOR}.${_ccm_PATCH} LANGUAGES CXX)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  set(CCM_TOP_LEVEL ON)
else()
  set(CCM_TOP_LEVEL OFF)
endif()
option(CCM_BUILD_TESTS "Build the tests" ${CCM_TOP_LEVEL})
option(CCM_BUILD_CLI "Build the ccm command" ${CCM_TOP_LEVEL})
option(CCM_BUILD_EXAMPLES "Build the examples" ${CCM_TOP_LEVEL})
option(CCM_BUILD_BENCH "Build the benchmarks in tests/bench" ${CCM_TOP_LEVEL})
option(CCM_INSTALL "Generate the install target" ${CCM_TOP_LEVEL})
option(CCM_WERROR "Treat warnings as errors in ccm's own targets" ${CCM_TOP_LEVEL})
option(CCM_NO_EXCEPTIONS "Build everything with -fno-exceptions -fno-rtti" OFF)
option(CCM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CCM_STATIC_CLI "Link the ccm command as a static PIE where the toolchain can" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CCM_NO_EXCEPTIONS)
  add_compile_options(-fno-exceptions -fno-rtti)
endif()
if(CCM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Options for our own targets only (never forced on a consumer, never on third_party code).
set(CCM_WARNINGS $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall -Wextra -Wpedantic>)
if(CCM_WERROR)
  list(APPEND CCM_WARNINGS $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Werror>)
endif()

file(GLOB CCM_LIBRARY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp")
list(FILTER CCM_LIBRARY_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(ccm STATIC ${CCM_LIBRARY_SOURCES})
add_library(ccm::ccm ALIAS ccm)
target_compile_features(ccm PUBLIC cxx_std_17)
target_include_directories(ccm
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/third_party)
# -ffp-contract=off: belt and braces only. Correctness and bit-identical results do not need it:
# every source includes src/ccm/detail/fp_contract_off.hpp first, and the predicates stay exact
# even under contraction (docs/determinism.md), so the plain one-line build gives the same bytes.
target_compile_options(ccm PRIVATE ${CCM_WARNINGS}
  $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
set_target_properties(ccm PROPERTIES CXX_EXTENSIONS OFF)
# The stages' `threads` options start std::thread workers (docs/threads.md).
find_package(Threads REQUIRED)
target_link_libraries(ccm PUBLIC Threads::Threads)

if(CCM_BUILD_CLI)
  file(GLOB CCM_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp")
  add_executable(ccm_cli ${CCM_CLI_SOURCES})
  set_target_properties(ccm_cli PROPERTIES OUTPUT_NAME ccm CXX_EXTENSIONS OFF)
  target_link_libraries(ccm_cli PRIVATE ccm)
  # `ccm run DIR --jobs N` runs images on std::thread workers (Threads::Threads comes with ccm).
  target_compile_options(ccm_cli PRIVATE ${CCM_WARNINGS})
  # A static PIE starts without the dynamic loader: no shared libraries to map, no symbols to
  # look up and relocate. That was about half of a dynamically linked `ccm --version` (2.8 ms;
  # static 1.4 ms), a twentieth of a small photo's whole `ccm run` and a seventh of its
  # `ccm lsd` (docs/threads.md#process-start). The code is the same, and so are the outputs.
  # Only where a threaded test program links and runs so (glibc has carried threads in libc
  # since 2.34; older static builds needed extra care), never with the sanitizers, whose
  # runtimes are shared libraries, nor when cross-compiling without an emulator.
  if(CCM_STATIC_CLI AND NOT CCM_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_LINK_OPTIONS -static-pie -pthread)
    check_cxx_source_runs([[
      #include <thread>
      int main() { int v = 0; std::thread t([&v] { v = 1; }); t.join(); return v == 1 ? 0 : 1; }
    ]] CCM_CAN_LINK_STATIC_PIE)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(CCM_CAN_LINK_STATIC_PIE)
      target_link_options(ccm_cli PRIVATE -static-pie)
    endif()
  endif()
endif()

if(CCM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CCM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(CCM_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS ccm EXPORT ccmTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(CCM_BUILD_CLI)
    install(TARGETS ccm_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
  install(DIRECTORY src/ccm DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp"
          PATTERN "*.h"
          PATTERN detail EXCLUDE)  # detail/: for ccm's own .cpp files only
  install(EXPORT ccmTargets NAMESPACE ccm:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ccm)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/ccmConfig.cmake"
       "include(CMakeFindDependencyMacro)\nfind_dependency(Threads)\n"
       "include(\"\${CMAKE_CURRENT_LIST_DIR}/ccmTargets.cmake\")\n")
  write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/ccmConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ccmConfig.cmake"
                "${CMAKE_CURRENT_BINARY_DIR}/ccmConfigVersion.cmake"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ccm)
  # pkg-config (Make, Meson, `cc $(pkg-config --cflags --libs ccm)`). Relocatable: paths are
  # relative to the .pc file. The library is static C++, so a C program also needs the C++
  # runtime: the C++ compiler's implicit libraries, less those every C link has anyway.
  set(_ccm_pc_libs "")
  if(CMAKE_THREAD_LIBS_INIT)
    string(APPEND _ccm_pc_libs " ${CMAKE_THREAD_LIBS_INIT}")
  endif()
  set(_ccm_runtime ${CMAKE_CXX_IMPLICIT_LINK_LIBRARIES})
  list(REMOVE_DUPLICATES _ccm_runtime)
  list(REMOVE_ITEM _ccm_runtime c gcc gcc_s gcc_eh)
  foreach(_lib IN LISTS _ccm_runtime)
    string(APPEND _ccm_pc_libs " -l${_lib}")
  endforeach()
  file(RELATIVE_PATH _ccm_pc_to_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
  string(REGEX REPLACE "/$" "" _ccm_pc_to_prefix "${_ccm_pc_to_prefix}")
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/ccm.pc"
       "prefix=\${pcfiledir}/${_ccm_pc_to_prefix}\n"
       "libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}\n"
       "includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}\n\n"
       "Name: ccm\n"
       "Description: Convex constrained meshes: resolution-independent superpixels (C and C++ API)\n"
       "Version: ${PROJECT_VERSION}\n"
       "Cflags: -I\${includedir}\n"
       "Libs: -L\${libdir} -lccm${_ccm_pc_libs}\n")
  install(FILES "${CMAKE_CURRENT_BINARY_DIR}/ccm.pc" DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endif()
