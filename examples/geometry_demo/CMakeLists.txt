# geometry_demo: two overlapping polygons, their overlap, contact line and normal, as SVG + JSON
# (plot.py renders the JSON as PNG with matplotlib). Run by scripts/demo.
add_executable(geometry_demo main.cpp)
target_link_libraries(geometry_demo PRIVATE gouge::core gouge_warnings)
