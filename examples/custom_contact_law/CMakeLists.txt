# A user's own contact law (cohesion) plugged into gouge::Simulation without touching the library.
add_executable(custom_contact_law main.cpp)
target_link_libraries(custom_contact_law PRIVATE gouge::core gouge_warnings)
