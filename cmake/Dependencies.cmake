# All third-party dependencies, each a Debian package installed by scripts/install-deps.
find_package(PkgConfig REQUIRED)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Ceres REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(TBB REQUIRED)
find_package(Boost REQUIRED COMPONENTS filesystem serialization system)
# Georeferencing (libproj-dev) and KML reading (libxml2-dev) for interchange/.
find_package(PROJ 9 REQUIRED CONFIG)
find_package(LibXml2 REQUIRED)

# Ipopt 3.11 ships no CMake config, only pkg-config.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# CBC through its own pkg-config file (brings Clp, Osi and CoinUtils).
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc osi-clp)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Debian's omplConfig.cmake gives variables, not targets; wrap them so that users link one name.
find_package(ompl REQUIRED)
if(NOT TARGET rescueplan::ompl)
  add_library(rescueplan_ompl INTERFACE)
  add_library(rescueplan::ompl ALIAS rescueplan_ompl)
  target_include_directories(rescueplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  # OMPL_LIBRARIES also names "ode" (an optional OMPL.app dependency) by bare name; keep only real files.
  foreach(lib IN LISTS OMPL_LIBRARIES)
    if(EXISTS "${lib}")
      target_link_libraries(rescueplan_ompl INTERFACE "${lib}")
    endif()
  endforeach()
endif()

if(RESCUEPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(RESCUEPLAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
