# CGAL is header-only here (Debian's libcgal-dev); its Eigen support is
# what triangulate_refine_and_fair_hole's fairing needs.
find_package(CGAL REQUIRED)
add_executable(cgal_fill cgal_fill.cc)
target_link_libraries(cgal_fill PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(cgal_fill PRIVATE CGAL_EIGEN3_ENABLED)
