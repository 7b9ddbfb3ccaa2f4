# The opt-in CGAL adapters (libnbclient/include/nb/cgal/), with both kernels, on tiny and
# degenerate inputs. The LEDA adapters build only where LEDA is installed (commercial).
if(NOT TARGET nbclient)
  return()
endif()
find_package(CGAL REQUIRED)
nubuck_add_gtest(nb_adapters_test LABELS client
  SOURCES mesh_adapters_test.cpp triangulation_adapters_test.cpp
  LIBRARIES nbclient CGAL::CGAL)

find_path(NUBUCK_LEDA_INCLUDE_DIR LEDA/graph/graph.h HINTS ENV LEDA_ROOT PATH_SUFFIXES incl include)
if(NUBUCK_LEDA_INCLUDE_DIR)
  find_library(NUBUCK_LEDA_LIBRARY NAMES leda LEDA HINTS ENV LEDA_ROOT)
  nubuck_add_gtest(nb_leda_adapters_test LABELS client
    SOURCES leda_adapters_test.cpp
    LIBRARIES nbclient ${NUBUCK_LEDA_LIBRARY})
  target_include_directories(nb_leda_adapters_test PRIVATE ${NUBUCK_LEDA_INCLUDE_DIR})
else()
  message(STATUS "LEDA not found: the LEDA adapter test is not built (set LEDA_ROOT)")
endif()
