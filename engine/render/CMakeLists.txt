# The only place GL (through OSMesa) is used. GLM is not needed: transforms are Eigen.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
vtr_library(vtr_render
  gl_program.cc
  gl_range_renderer.cc
  mesh_closure.cc
  osmesa_context.cc
  range_renderer.cc
  render_view.cc
  raycast_range_renderer.cc)
target_link_libraries(vtr_render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA)
