# The packages plga-bench's libraries link, found the same way by the build and by an installed
# plga-benchConfig.cmake (so a project that links plga::harness finds what it needs). Debian 12's -dev packages.
find_package(Bullet REQUIRED)          # CMake's FindBullet: Debian's CONFIG package has broken paths
# OpenCV: Debian's per-module -dev packages (a fraction of libopencv-dev) ship no CMake config
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  foreach(m core imgproc imgcodecs)
    if(NOT TARGET opencv_${m})
      find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
      add_library(opencv_${m} UNKNOWN IMPORTED)
      set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION ${OPENCV_${m}_LIBRARY}
                            INTERFACE_INCLUDE_DIRECTORIES ${OPENCV_INCLUDE_DIR})
    endif()
  endforeach()
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.74 REQUIRED)      # Boost.Math, header-only: the t distribution of the Welch tests
find_package(OpenSSL REQUIRED)
find_package(CURL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# plga-bench export --format hdf5: Debian's serial libhdf5-dev (pkg-config; FindHDF5 needs a C compiler)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
# libtorch-dev's config lives in /usr/lib/<arch>/cmake/Torch, on CMake's default search path; only
# src/policy links it (privately), so no other target sees torch headers
find_package(Torch REQUIRED)
