# dusk_gl: headless GL 4.5 contexts (OSMesa and EGL, loaded with dlopen when a context is made, so
# that other commands do not pay for them), programs with #include, textures, framebuffers, meshes,
# pass timing; the shaders of shaders/, embedded.
dusk_module(gl
  SOURCES context.cpp framebuffer.cpp mesh.cpp pass_clock.cpp shader.cpp texture.cpp
  PUBLIC dusk_foundation
  PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(dusk_gl PRIVATE ${osmesa_INCLUDE_DIRS} ${egl_INCLUDE_DIRS})
file(GLOB_RECURSE dusk_shaders CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/shaders/*.glsl
     ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.comp)
set(dusk_shader_pairs)
foreach(s IN LISTS dusk_shaders)
  list(APPEND dusk_shader_pairs "${s}=${PROJECT_SOURCE_DIR}/shaders/${s}")
endforeach()
dusk_embed_files(TARGET dusk_gl NAME embeddedShader FILES ${dusk_shader_pairs})
