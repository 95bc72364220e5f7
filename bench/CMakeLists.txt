find_package(benchmark REQUIRED)
find_package(VTK 9 QUIET COMPONENTS FiltersCore CommonCore CommonDataModel CommonExecutionModel)
add_executable(bench_meshing bench_meshing.cpp)
target_link_libraries(bench_meshing PRIVATE oe_core oe_warnings benchmark::benchmark)
if(VTK_FOUND)
  message(STATUS "bench: comparing against VTK ${VTK_VERSION} vtkFlyingEdges3D")
  add_library(oe_vtk_peer STATIC VtkFlyingEdgesPeer.cpp)
  set_target_properties(oe_vtk_peer PROPERTIES CXX_STANDARD 17)  # VTK 9.1 headers are not C++20-clean
  target_link_libraries(oe_vtk_peer PRIVATE ${VTK_LIBRARIES})
  target_compile_definitions(bench_meshing PRIVATE OE_HAVE_VTK=1)
  target_link_libraries(bench_meshing PRIVATE oe_vtk_peer)
else()
  message(STATUS "bench: VTK 9 not found, meshing benchmark runs without its peer")
endif()

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE oe_core oe_render oe_warnings benchmark::benchmark)

add_executable(bench_edit bench_edit.cpp)
target_link_libraries(bench_edit PRIVATE oe_core oe_warnings benchmark::benchmark TBB::tbb)

add_executable(bench_scenefile bench_scenefile.cpp)
target_link_libraries(bench_scenefile PRIVATE oe_core oe_warnings benchmark::benchmark)

add_executable(bench_lod bench_lod.cpp)
target_link_libraries(bench_lod PRIVATE oe_core oe_warnings benchmark::benchmark)

add_executable(bench_stream bench_stream.cpp)
target_link_libraries(bench_stream PRIVATE oe_core oe_render oe_warnings)
