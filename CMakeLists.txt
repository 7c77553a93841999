cmake_minimum_required(VERSION 3.16)
project(Mesh_denoising VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Before find_package(CGAL), which would otherwise switch BUILD_TESTING off.
include(CTest)

option(MESH_DENOISING_BUILD_EXAMPLES "Build the examples and the command-line tool" ON)
option(MESH_DENOISING_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(MESH_DENOISING_BUILD_FUZZER "Build the libFuzzer target (clang only)" OFF)
option(MESH_DENOISING_WITH_OPENMESH "Test on OpenMesh meshes if OpenMesh is found" ON)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

# TBB is optional: it serves CGAL::Parallel_tag. The package itself does not link it; a program
# that wants parallel runs links CGAL::TBB_support, as the programs here do when TBB is found.
option(MESH_DENOISING_WITH_TBB "Link the tests, examples and benchmarks with TBB if found" ON)
set(MESH_DENOISING_TBB_TARGET "")
if(MESH_DENOISING_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
  if(TARGET CGAL::TBB_support)
    set(MESH_DENOISING_TBB_TARGET CGAL::TBB_support)
    message(STATUS "TBB found: CGAL::Parallel_tag runs in parallel")
  endif()
endif()
if(NOT MESH_DENOISING_TBB_TARGET)
  message(STATUS "Without TBB: CGAL::Parallel_if_available_tag runs sequentially")
endif()

add_library(Mesh_denoising INTERFACE)
add_library(Mesh_denoising::Mesh_denoising ALIAS Mesh_denoising)
target_include_directories(Mesh_denoising INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Mesh_denoising INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(Mesh_denoising INTERFACE cxx_std_17)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(MESH_DENOISING_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/examples/data)
# The shared data set of the project; tests that need it skip when it is absent.
set(MESH_DENOISING_SHARED_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared/data
    CACHE PATH "Folder of the shared test meshes (clean/, noisy/, large/)")

if(MESH_DENOISING_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MESH_DENOISING_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(MESH_DENOISING_BUILD_FUZZER)
  add_subdirectory(test/fuzz)
endif()

# The manual (Doxygen): cmake --build build --target doc, into build/doc/html. Any Doxygen
# warning fails the target. Formulas are drawn by MathJax, by default Debian's libjs-mathjax.
find_package(Doxygen QUIET)
set(MESH_DENOISING_MATHJAX_URL "file:///usr/share/javascript/mathjax" CACHE STRING
    "Where the manual's pages load MathJax 2 from")
set(MESH_DENOISING_DOC_OUTPUT ${CMAKE_BINARY_DIR}/doc)
if(DOXYGEN_EXECUTABLE)
  configure_file(doc/Doxyfile.in ${MESH_DENOISING_DOC_OUTPUT}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOC_DIR=${MESH_DENOISING_DOC_OUTPUT}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/doc/run_doxygen.cmake
    COMMENT "Building the manual in ${MESH_DENOISING_DOC_OUTPUT}/html" VERBATIM)
else()
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E echo "The manual needs Doxygen: apt-get install doxygen, then configure again"
    COMMAND ${CMAKE_COMMAND} -E false VERBATIM)
endif()

# Installation: headers and a CMake package, so that downstream code writes
#   find_package(Mesh_denoising) and target_link_libraries(app Mesh_denoising::Mesh_denoising)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Mesh_denoising EXPORT Mesh_denoisingTargets)
set(MESH_DENOISING_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Mesh_denoising)
install(EXPORT Mesh_denoisingTargets NAMESPACE Mesh_denoising:: DESTINATION ${MESH_DENOISING_CMAKE_DIR})
configure_package_config_file(cmake/Mesh_denoisingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Mesh_denoisingConfig.cmake
  INSTALL_DESTINATION ${MESH_DENOISING_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Mesh_denoisingConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Mesh_denoisingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Mesh_denoisingConfigVersion.cmake
        DESTINATION ${MESH_DENOISING_CMAKE_DIR})
if(MESH_DENOISING_BUILD_EXAMPLES)
  install(TARGETS bilateral_denoise RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
