# geodesy: map grids through PROJ (meridian convergence, point scale, lat/lon <-> grid E/N); Qt-free like core.
add_library(nf_geodesy STATIC
  grid_system.cpp
  proj_handles.cpp)
target_include_directories(nf_geodesy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(nf_geodesy PUBLIC nf_core PRIVATE PROJ::proj)
