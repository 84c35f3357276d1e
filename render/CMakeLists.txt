# dusk_render: the headless GL renderer. It fills in with the render-core issue; for now it only
# carries the GL context libraries so that everything linking it is ready for them.
add_library(dusk_render INTERFACE)
target_link_libraries(dusk_render INTERFACE dusk_bake PkgConfig::osmesa PkgConfig::egl)
