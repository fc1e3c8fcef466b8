cmake_minimum_required(VERSION 3.20)
project(cmerl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# The target instruction set. Portable by default (x86-64-v3: AVX2 and FMA, on every x86-64 CPU
# since 2015, Intel and AMD alike), so one build gives the same bits on any such CPU and the
# regression's bit-exact layer compares there (pipelines/golden/golden.h). `-DCMERL_ARCH=native` for
# speed studies (AVX-512 in Eigen's own kernels); the goldens then compare within their band only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(CMERL_ARCH_DEFAULT "x86-64-v3")
else()
  set(CMERL_ARCH_DEFAULT "native")
endif()
set(CMERL_ARCH "${CMERL_ARCH_DEFAULT}" CACHE STRING "-march= target: x86-64-v3 (portable) or native")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(WITH_CHOLMOD "Build the SuiteSparse CHOLMOD backend" ON)
option(WITH_CERES "Build the Ceres least-squares backend" ON)
option(BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(BUILD_TESTING "Build the GoogleTest suite" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on every target (`make check-sanitize`).
option(CMERL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer targets of tests/fuzz (clang only): every target is built with coverage
# instrumentation, so that the fuzzers see the branches of the readers they drive.
option(CMERL_FUZZ "Build the libFuzzer targets (clang)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_library(LAPACKE_LIBRARY lapacke REQUIRED)

# The code version that manifests carry: the git commit, with "-dirty" for uncommitted changes.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE CMERL_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT CMERL_GIT_VERSION)
  set(CMERL_GIT_VERSION "unknown")
endif()
# The source key that `cmerl reproduce` caches under: a hash of the tracked files that make
# results and reports (not the README, the experiment files, which are hashed into each run's
# config, the goldens and claims of data/reference, or the evidence store of data/results), so
# a commit that only edits documentation or adds evidence reruns nothing.
# "-dirty" when those files have uncommitted changes. Both are computed when CMake configures;
# `make build` reconfigures every time, a bare `cmake --build` after a commit does not.
set(CMERL_KEY_PATHS backends data algorithms pipelines reports bench CMakeLists.txt)
execute_process(COMMAND git ls-tree -r HEAD -- ${CMERL_KEY_PATHS}
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE CMERL_TREE ERROR_QUIET)
string(REGEX REPLACE "[^\n]*\t(pipelines/experiments|data/reference|data/results)/[^\n]*\n" "" CMERL_TREE "${CMERL_TREE}")
string(SHA1 CMERL_SOURCE_KEY "${CMERL_TREE}")
string(SUBSTRING "${CMERL_SOURCE_KEY}" 0 16 CMERL_SOURCE_KEY)
execute_process(COMMAND git status --porcelain -- ${CMERL_KEY_PATHS} ":!pipelines/experiments" ":!data/reference" ":!data/results"
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE CMERL_DIRTY ERROR_QUIET)
if(CMERL_DIRTY)
  string(APPEND CMERL_SOURCE_KEY "-dirty")
endif()
configure_file(${CMAKE_SOURCE_DIR}/pipelines/run/version.h.in ${CMAKE_BINARY_DIR}/generated/version.h)

add_compile_options(-Wall -Wextra -Wno-unused-parameter
                    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
# GCC fuses a multiply and an add into an FMA across statements by default, clang only within
# one: clang builds (make check-sanitize) fuse as GCC does, nearer the bits of the GCC build.
add_compile_options($<$<CXX_COMPILER_ID:Clang>:-ffp-contract=fast>)
if(CMERL_SANITIZE)
  # Undefined behaviour stops the process (no recovery), so that a test fails on it.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CMERL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CMERL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
include_directories(${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)

# Every layer is a static library named cmerl_<layer>, exported as cmerl::<layer>; the Python
# module links them into a shared object, so their code is position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)
# Headers install as <prefix>/include/cmerl/<layer>/…; the code includes them as "<layer>/…",
# so both include/ (for <cmerl/…>) and include/cmerl are on an installed target's path.
set(CMERL_INSTALL_INCLUDES ${CMAKE_INSTALL_INCLUDEDIR} ${CMAKE_INSTALL_INCLUDEDIR}/cmerl)
function(cmerl_layer name)
  add_library(cmerl_${name} ${ARGN})
  add_library(cmerl::${name} ALIAS cmerl_${name})
  set_target_properties(cmerl_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(cmerl_${name} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
      "$<INSTALL_INTERFACE:${CMERL_INSTALL_INCLUDES}>")
endfunction()

# --- backends: numerics behind small interfaces ---------------------------------------------
file(GLOB_RECURSE BACKEND_SOURCES CONFIGURE_DEPENDS backends/*.cc)
list(FILTER BACKEND_SOURCES EXCLUDE REGEX ".*/backends/torch_network\\.cc$")  # its own module, below
cmerl_layer(backends ${BACKEND_SOURCES})
target_link_libraries(cmerl_backends PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${LAPACKE_LIBRARY} ${LAPACK_LIBRARIES} ${BLAS_LIBRARIES} ${CMAKE_DL_LIBS})
# The ISA is part of the interface: Eigen's alignment of its objects follows the vector width
# (32 bytes for AVX2, 16 for SSE2), so every translation unit that shares Eigen types with
# cmerl, a consumer's included, must be compiled for the same -march (a consumer built for
# SSE2 freed cmerl's 32-byte-aligned blocks as 16-byte ones: "double free or corruption").
target_compile_options(cmerl_backends PUBLIC -march=${CMERL_ARCH})
# Eigen's large products go to the system BLAS (OpenBLAS): measured 105 against 61 GFLOP/s for a
# 4000² GEMM on two cores.
target_compile_definitions(cmerl_backends PUBLIC EIGEN_USE_BLAS)
if(WITH_CHOLMOD)
  list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/Ceres)
  find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
  target_include_directories(cmerl_backends PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(cmerl_backends PUBLIC ${CHOLMOD_LIBRARY})
  target_compile_definitions(cmerl_backends PUBLIC CMERL_WITH_CHOLMOD=1)
endif()
# The neural-network layer (backends/neural_network.h) on libtorch, whose headers only
# torch_network.cc includes: it is a module of its own, libcmerl_torch.so beside the executable
# (an install's in <libdir>/cmerl), which the first network loads (neural_network.cc). Nothing
# links libtorch, so the processes that make no network do not load its 286 libraries.
find_package(Torch REQUIRED)
add_library(cmerl_torch MODULE backends/torch_network.cc)
set_target_properties(cmerl_torch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(cmerl_torch PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_options(cmerl_torch PRIVATE -march=${CMERL_ARCH})  # Eigen's alignment, as above
target_link_libraries(cmerl_torch PRIVATE Eigen3::Eigen ${TORCH_LIBRARIES})
if(NOT CMERL_SANITIZE)  # a sanitized module leaves the runtime's symbols to the executable
  target_link_options(cmerl_torch PRIVATE -Wl,--no-undefined)  # it needs nothing from cmerl
endif()
add_dependencies(cmerl_backends cmerl_torch)  # whatever links cmerl finds the module built
# clang 14 cannot instantiate libtorch's headers (c10::IValue, an incomplete type in ATen's List)
# as C++20; as C++17 it can, and this file needs nothing newer.
set_source_files_properties(backends/torch_network.cc PROPERTIES COMPILE_OPTIONS
                            "-Wno-extra;$<$<CXX_COMPILER_ID:Clang>:-std=c++17>")
# The loader reads the version from torch's header (a macro) and looks for an install's module
# under the library folder.
find_path(CMERL_TORCH_VERSION_DIR torch/version.h PATHS ${TORCH_INCLUDE_DIRS} NO_DEFAULT_PATH REQUIRED)
set_property(SOURCE backends/neural_network.cc APPEND PROPERTY INCLUDE_DIRECTORIES ${CMERL_TORCH_VERSION_DIR})
set_property(SOURCE backends/neural_network.cc APPEND PROPERTY COMPILE_DEFINITIONS
             CMERL_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
if(WITH_CERES)
  find_package(Ceres REQUIRED)
  target_link_libraries(cmerl_backends PUBLIC Ceres::ceres)
  target_compile_definitions(cmerl_backends PUBLIC CMERL_WITH_CERES=1)
endif()

# --- data: MDPs, rollouts, datasets ----------------------------------------------------------
file(GLOB DATA_SOURCES CONFIGURE_DEPENDS data/*.cc data/mdps/*.cc)
cmerl_layer(data ${DATA_SOURCES})
target_link_libraries(cmerl_data PUBLIC cmerl_backends)

# --- algorithms: transition models and planners ----------------------------------------------
file(GLOB_RECURSE ALGORITHM_SOURCES CONFIGURE_DEPENDS algorithms/*.cc)
cmerl_layer(algorithms ${ALGORITHM_SOURCES})
target_link_libraries(cmerl_algorithms PUBLIC cmerl_data)

# --- reports: results files -> statistics, figures, tables -----------------------------------
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS reports/*.cc)
cmerl_layer(reports ${REPORT_SOURCES})
target_link_libraries(cmerl_reports PUBLIC cmerl_data nlohmann_json::nlohmann_json yaml-cpp)

# --- pipelines: the loop, configs, experiments, the command line -----------------------------
file(GLOB_RECURSE PIPELINE_SOURCES CONFIGURE_DEPENDS pipelines/*.cc)
list(FILTER PIPELINE_SOURCES EXCLUDE REGEX ".*/pipelines/cli/.*")
cmerl_layer(pipelines ${PIPELINE_SOURCES})
target_link_libraries(cmerl_pipelines PUBLIC cmerl_algorithms cmerl_reports yaml-cpp
                      nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# cmerl::cmerl: everything, for a project that uses MDPs, models and the loop.
add_library(cmerl_all INTERFACE)
set_target_properties(cmerl_all PROPERTIES EXPORT_NAME cmerl)
target_link_libraries(cmerl_all INTERFACE cmerl_pipelines)
add_library(cmerl::cmerl ALIAS cmerl_all)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS pipelines/cli/*.cc)
add_executable(cmerl ${CLI_SOURCES})
target_link_libraries(cmerl PRIVATE cmerl_pipelines CLI11::CLI11)

# The data root (pipelines/run/data_root.h): the build tree's share/cmerl is a link to the sources,
# an install's holds a copy of the experiments and the reference data.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/share/cmerl SYMBOLIC)

# --- install: the executable, the libraries and headers, the data, a CMake package ----------
install(TARGETS cmerl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS cmerl_torch LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmerl)
install(TARGETS cmerl_backends cmerl_data cmerl_algorithms cmerl_reports cmerl_pipelines
                cmerl_all
        EXPORT cmerlTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(layer backends data algorithms reports pipelines)
  install(DIRECTORY ${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/cmerl/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(DIRECTORY pipelines/experiments/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cmerl/pipelines/experiments)
install(DIRECTORY data/reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/cmerl/data/reference)
include(CMakePackageConfigHelpers)
set(CMERL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/cmerl)
install(EXPORT cmerlTargets NAMESPACE cmerl:: DESTINATION ${CMERL_CMAKE_DIR})
configure_package_config_file(cmake/cmerlConfig.cmake.in ${CMAKE_BINARY_DIR}/cmerlConfig.cmake
                              INSTALL_DESTINATION ${CMERL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmerlConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmerlConfig.cmake ${CMAKE_BINARY_DIR}/cmerlConfigVersion.cmake
        DESTINATION ${CMERL_CMAKE_DIR})

# --- python: `import cmerl` (python/), when pybind11 and Python's headers are present -------
option(WITH_PYTHON "Build the Python module (pybind11)" ON)
if(WITH_PYTHON)
  # Debian's interpreter, whose packages (python3-numpy, -pytest, -scipy, -pandas) the install
  # script installs, before any other python3 on PATH (pyenv's has none of them).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG)
endif()
if(WITH_PYTHON AND Python3_FOUND AND pybind11_FOUND)
  add_subdirectory(python)
  set(CMERL_HAVE_PYTHON ON)
endif()

if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cc)
  add_executable(cmerl_tests ${TEST_SOURCES})
  target_link_libraries(cmerl_tests PRIVATE cmerl_pipelines GTest::gtest_main)
  # Tests read fixtures from the sources; the libraries and the executable never do.
  target_compile_definitions(cmerl_tests PRIVATE CMERL_BINARY="$<TARGET_FILE:cmerl>"
                             CMERL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # GCC 12 flags Eigen's AVX-512 packet loads when a fixed-size Vector2d/3d is assigned to a
  # dynamic vector (a dead branch for those sizes): a false positive, silenced for the tests.
  target_compile_options(cmerl_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  add_dependencies(cmerl_tests cmerl)
  include(GoogleTest)
  gtest_discover_tests(cmerl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # A single-node Slurm cluster on localhost runs a small experiment through
  # `reproduce --executor slurm`, one task killed and resubmitted, against the local executor.
  # It needs root and Slurm (CI has both); elsewhere it exits 77 and ctest reports it skipped.
  add_test(NAME slurm_local_cluster
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/slurm/local_cluster_test.sh $<TARGET_FILE:cmerl>)
  set_tests_properties(slurm_local_cluster PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE
                       TIMEOUT 600)
  # docs/claims.md, generated by `make claims` from the registry and the evidence store.
  add_test(NAME claims_page_current
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/claims/claims_page_test.sh $<TARGET_FILE:cmerl>
                   ${CMAKE_SOURCE_DIR})
  # The report from the evidence store in headless chromium: pages load, images show, links resolve.
  add_test(NAME report_in_browser
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/report/browser_test.sh $<TARGET_FILE:cmerl>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(report_in_browser PROPERTIES TIMEOUT 300)
  # A results folder on a full disk (a tiny tmpfs): one line, no partial files, and a resume
  # once space is freed. It needs root to mount; elsewhere it exits 77 and ctest reports it skipped.
  add_test(NAME full_disk
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/reliability/full_disk_test.sh $<TARGET_FILE:cmerl>
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(full_disk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The installed CMake package, used by a consumer project (tests/package).
  add_test(NAME package_consumer
           COMMAND bash ${CMAKE_SOURCE_DIR}/tests/package/consumer_test.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_SOURCE_DIR})
  set_tests_properties(package_consumer PROPERTIES TIMEOUT 600)
  if(CMERL_HAVE_PYTHON)
    # The Python module's tests (tests/python, pytest) against the command line's output.
    add_test(NAME python_module
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_SOURCE_DIR}/tests/python)
    set_tests_properties(python_module PROPERTIES TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;CMERL_BINARY=$<TARGET_FILE:cmerl>")
  endif()

  # The fuzz targets' inputs (tests/fuzz/corpus: the corpus and every crash found, once fixed),
  # replayed through each target's harness in every build: a crash found once stays fixed.
  file(GLOB FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/*_fuzz.cc)
  foreach(source ${FUZZ_SOURCES})
    get_filename_component(target ${source} NAME_WE)
    add_executable(cmerl_${target}_replay ${source} tests/fuzz/replay_main.cc)
    target_link_libraries(cmerl_${target}_replay PRIVATE cmerl_pipelines)
    add_test(NAME ${target}_corpus
             COMMAND cmerl_${target}_replay ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/${target})
    if(CMERL_FUZZ)
      add_executable(cmerl_${target} ${source})
      target_link_libraries(cmerl_${target} PRIVATE cmerl_pipelines)
      target_link_options(cmerl_${target} PRIVATE -fsanitize=fuzzer)
    endif()
  endforeach()
endif()

if(BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cc)
  if(BENCH_SOURCES)
    add_executable(cmerl_bench ${BENCH_SOURCES})
    target_link_libraries(cmerl_bench PRIVATE cmerl_pipelines benchmark::benchmark_main)
  endif()
  add_executable(cmerl_bench_report bench/report/bench_report.cc)
  target_link_libraries(cmerl_bench_report PRIVATE nlohmann_json::nlohmann_json)
endif()
