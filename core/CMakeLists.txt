# core: the Qt-free numerical heart (units, parameters, simulator, estimator, recordings, analysis).
file(GLOB_RECURSE NF_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(nf_core STATIC ${NF_CORE_SOURCES})
target_include_directories(nf_core PUBLIC ${PROJECT_SOURCE_DIR})
# omp simd pragmas only (no OpenMP runtime): lets the reductions of the estimator vectorise.
target_compile_options(nf_core PRIVATE -fopenmp-simd)
target_link_libraries(nf_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
