# Dependencies, all from Debian 12 packages:
#   libcgal-dev (5.5), libboost-dev, libgmp-dev, libmpfr-dev, catch2 (2.13).
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
# The smoothing sweeps run on two threads (optimize/smooth_vertices.cpp).
find_package(Threads REQUIRED)
# CGAL's own flags must not lower our optimisation level.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
