# Finds every third-party dependency the idiomatic way for Debian 12 and stops
# with the name of the Debian package to install when one is missing.

macro(candela_require found package_name debian_package)
  if(NOT ${found})
    message(FATAL_ERROR
      "Candela needs ${package_name}, which was not found.\n"
      "On Debian 12 install it with:  apt-get install ${debian_package}\n"
      "(scripts/setup installs every dependency.)")
  endif()
endmacro()

find_package(embree 3 QUIET)
candela_require(embree_FOUND "Embree 3" libembree-dev)

find_package(OpenEXR 3 CONFIG QUIET)
candela_require(OpenEXR_FOUND "OpenEXR 3" libopenexr-dev)

# OpenColorIO: Debian ships no usable CMake config, only pkg-config; use a
# config package where one exists (other distributions, source builds).
find_package(OpenColorIO 2 CONFIG QUIET)
if(OpenColorIO_FOUND AND TARGET OpenColorIO::OpenColorIO)
  add_library(candela_ocio INTERFACE)
  target_link_libraries(candela_ocio INTERFACE OpenColorIO::OpenColorIO)
else()
  find_package(PkgConfig QUIET)
  candela_require(PKG_CONFIG_FOUND "pkg-config (to find OpenColorIO)" pkg-config)
  pkg_check_modules(OCIO QUIET IMPORTED_TARGET OpenColorIO>=2.1)
  candela_require(OCIO_FOUND "OpenColorIO 2.1" libopencolorio-dev)
  add_library(candela_ocio INTERFACE)
  target_link_libraries(candela_ocio INTERFACE PkgConfig::OCIO)
endif()

find_package(glm CONFIG QUIET)
candela_require(glm_FOUND "GLM" libglm-dev)

find_package(TinyGLTF CONFIG QUIET)
candela_require(TinyGLTF_FOUND "TinyGLTF" libtinygltf-dev)

find_package(nlohmann_json 3 CONFIG QUIET)
candela_require(nlohmann_json_FOUND "nlohmann JSON" nlohmann-json3-dev)

find_package(TBB CONFIG QUIET)
candela_require(TBB_FOUND "oneTBB" libtbb-dev)

find_package(CLI11 CONFIG QUIET)
candela_require(CLI11_FOUND "CLI11" libcli11-dev)

if(CANDELA_BUILD_TESTS)
  find_package(GTest QUIET)
  candela_require(GTest_FOUND "GoogleTest" libgtest-dev)
endif()
if(CANDELA_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  candela_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()

# The CIE tables are generated into the source tree from colord-data by
# spectral/tools/generate_cie_data.py; the build itself needs no data package.
